//! `terrain.csv`, the terrain file `trackride simulate --report` and `trackride terrain`
//! share.

use crate::run_dir::OutputFile;
use anyhow::Result;
use std::io::Write;
use trackride_terrain::{TerrainProfiles, Track};

/// `terrain.csv`: distance and both tracks, raw and enveloped, m (shortest round-trip text).
pub fn write_terrain_csv(mut f: OutputFile, profiles: &TerrainProfiles) -> Result<()> {
    let (raw, env) = (&profiles.raw, &profiles.enveloped);
    let mut text = String::from("distance_m,left_m,right_m,left_enveloped_m,right_enveloped_m\n");
    let mut b = ryu::Buffer::new();
    for i in 0..raw.len() {
        let row = [
            i as f64 * raw.spacing_m(),
            raw.track(Track::Left)[i],
            raw.track(Track::Right)[i],
            env.track(Track::Left)[i],
            env.track(Track::Right)[i],
        ];
        for (j, x) in row.iter().enumerate() {
            if j > 0 {
                text.push(',');
            }
            text.push_str(b.format(*x));
        }
        text.push('\n');
        if text.len() >= 1 << 20 {
            f.writer()
                .write_all(text.as_bytes())
                .map_err(|e| f.error(e))?;
            text.clear();
        }
    }
    f.writer()
        .write_all(text.as_bytes())
        .map_err(|e| f.error(e))?;
    f.finish()
}
