//! No non-finite number reaches an output. [`FiniteWatch`] sees a run's samples and keeps the
//! first value that is NaN or infinite, with its time, channel and station, so the run fails
//! with them instead of writing `NaN` or `null`; [`check`] walks any serialisable result (a
//! summary, a comfort report) and names the first non-finite field, as JSON would silently
//! write it as `null`.

use serde::ser::{self, Serialize};
use std::fmt;
use trackride_core::{Observer, Sample};

/// The first non-finite value of a run: when, in which channel, at which station.
#[derive(Debug, Clone, PartialEq)]
pub struct NonFiniteSample {
    pub t_s: f64,
    pub channel: &'static str,
    /// `L3`, `R1`, ...; None for a hull or driver channel.
    pub station: Option<String>,
    pub value: f64,
}

impl fmt::Display for NonFiniteSample {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "the run produced a non-finite {} ({})",
            self.channel, self.value
        )?;
        if let Some(st) = &self.station {
            write!(f, " at station {st}")?;
        }
        write!(f, " at t = {:.4} s", self.t_s)
    }
}

/// Watches every sample; [`FiniteWatch::check`] after the run.
#[derive(Debug, Clone, Default)]
pub struct FiniteWatch {
    first: Option<NonFiniteSample>,
}

/// Hull and driver channels of a sample, by state index (q then q̇, MODEL.md §1).
const STATE_NAMES: [&str; 6] = [
    "bounce",
    "pitch",
    "roll",
    "bounce velocity",
    "pitch velocity",
    "roll velocity",
];

impl FiniteWatch {
    /// Ok when every sample seen was finite, else the first non-finite one.
    pub fn check(&self) -> Result<(), NonFiniteSample> {
        match &self.first {
            None => Ok(()),
            Some(bad) => Err(bad.clone()),
        }
    }

    fn note(&mut self, t_s: f64, channel: &'static str, station: Option<String>, value: f64) {
        self.first = Some(NonFiniteSample {
            t_s,
            channel,
            station,
            value,
        });
    }
}

/// Station `k` of `n` (left 1.., then right 1..), as the outputs name it.
fn station_name(k: usize, n: usize) -> String {
    let per_side = (n / 2).max(1);
    let side = if k < per_side { 'L' } else { 'R' };
    format!("{side}{}", k % per_side + 1)
}

impl Observer for FiniteWatch {
    fn observe(&mut self, s: &Sample<'_>) {
        if self.first.is_some() {
            return;
        }
        let t = s.t_s;
        let scalars = [
            ("time", t),
            ("distance", s.distance_m),
            ("speed", s.speed_m_s),
            ("longitudinal acceleration", s.longitudinal_acc_m_s2),
            ("driver acceleration", s.driver_acc_m_s2),
            ("driver displacement", s.driver_disp_m),
        ];
        if let Some(&(channel, v)) = scalars.iter().find(|(_, v)| !v.is_finite()) {
            return self.note(t, channel, None, v);
        }
        let dof = s.accelerations.len();
        if let Some((i, &v)) = s.state.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            // the hull's three motions, then the arms' (one per station), then their rates
            let (channel, station) = match i {
                0..=2 => (STATE_NAMES[i], None),
                i if i < dof => ("arm angle", Some(i - 3)),
                i if i < dof + 3 => (STATE_NAMES[i - dof + 3], None),
                i => ("arm rate", Some(i - dof - 3)),
            };
            let n = s.stations.len();
            return self.note(t, channel, station.map(|k| station_name(k, n)), v);
        }
        if let Some((i, &v)) = s
            .accelerations
            .iter()
            .enumerate()
            .find(|(_, v)| !v.is_finite())
        {
            let n = s.stations.len();
            let (channel, station) = match i {
                0 => ("bounce acceleration", None),
                1 => ("pitch acceleration", None),
                2 => ("roll acceleration", None),
                i => ("arm acceleration", Some(station_name(i - 3, n))),
            };
            return self.note(t, channel, station, v);
        }
        let n = s.stations.len();
        for (k, st) in s.stations.iter().enumerate() {
            for (channel, v) in [
                ("arm angle", st.arm_angle_rad),
                ("pad force", st.contact_force_n),
                ("gas pressure", st.gas_gauge_pressure_pa),
                ("spring torque", st.spring_torque_n_m),
                ("damper power", st.damper_power_w),
                ("applied damping", st.applied_damping_n_s_per_m),
                ("actuator force", st.actuator_force_n),
                ("actuator power", st.actuator_power_w),
            ] {
                if !v.is_finite() {
                    return self.note(t, channel, Some(station_name(k, n)), v);
                }
            }
        }
        if let Some((k, &v)) = s.road_m.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            self.note(t, "road height", Some(station_name(k, n)), v);
        }
    }
}

/// A non-finite number in a result: its place (`comfort.third_octave[3].rms`) and value.
#[derive(Debug, Clone, PartialEq)]
pub struct NonFiniteField {
    pub path: String,
    pub value: f64,
}

impl fmt::Display for NonFiniteField {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "`{}` is not a finite number ({})", self.path, self.value)
    }
}

/// Ok when every number in `value` (as serde sees it) is finite; else the first that is not,
/// with its path from the root named `root`.
pub fn check<T: Serialize + ?Sized>(value: &T, root: &str) -> Result<(), NonFiniteField> {
    let mut walker = Walker {
        path: vec![root.to_string()],
    };
    match value.serialize(&mut walker) {
        Ok(()) => Ok(()),
        Err(Stop::NonFinite(e)) => Err(e),
        Err(Stop::Custom(_)) => Ok(()), // a value serde itself cannot write is not ours to judge
    }
}

/// Walks a value in serialisation order, keeping the path to where it is.
struct Walker {
    path: Vec<String>,
}

impl Walker {
    fn number(&self, v: f64) -> Result<(), Stop> {
        if v.is_finite() {
            Ok(())
        } else {
            Err(Stop::NonFinite(NonFiniteField {
                path: self.path.concat(),
                value: v,
            }))
        }
    }

    fn inside<T: Serialize + ?Sized>(&mut self, step: String, value: &T) -> Result<(), Stop> {
        self.path.push(step);
        let r = value.serialize(&mut *self);
        self.path.pop();
        r
    }
}

#[derive(Debug)]
enum Stop {
    NonFinite(NonFiniteField),
    Custom(String),
}

impl fmt::Display for Stop {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Stop::NonFinite(e) => e.fmt(f),
            Stop::Custom(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for Stop {}

impl ser::Error for Stop {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        Stop::Custom(msg.to_string())
    }
}

/// Serializer methods of values that hold no float.
macro_rules! no_float {
    ($($name:ident: $t:ty),*) => {
        $(fn $name(self, _: $t) -> Result<(), Stop> { Ok(()) })*
    };
}

impl<'a> ser::Serializer for &'a mut Walker {
    type Ok = ();
    type Error = Stop;
    type SerializeSeq = Seq<'a>;
    type SerializeTuple = Seq<'a>;
    type SerializeTupleStruct = Seq<'a>;
    type SerializeTupleVariant = Seq<'a>;
    type SerializeMap = Map<'a>;
    type SerializeStruct = &'a mut Walker;
    type SerializeStructVariant = &'a mut Walker;

    no_float!(serialize_bool: bool, serialize_i8: i8, serialize_i16: i16, serialize_i32: i32,
        serialize_i64: i64, serialize_i128: i128, serialize_u8: u8, serialize_u16: u16,
        serialize_u32: u32, serialize_u64: u64, serialize_u128: u128, serialize_char: char,
        serialize_str: &str, serialize_bytes: &[u8], serialize_unit_struct: &'static str);

    fn serialize_f32(self, v: f32) -> Result<(), Stop> {
        self.number(f64::from(v))
    }
    fn serialize_f64(self, v: f64) -> Result<(), Stop> {
        self.number(v)
    }
    fn serialize_none(self) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_some<T: Serialize + ?Sized>(self, value: &T) -> Result<(), Stop> {
        value.serialize(self)
    }
    fn serialize_unit(self) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_unit_variant(self, _: &'static str, _: u32, _: &'static str) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        value: &T,
    ) -> Result<(), Stop> {
        value.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        value: &T,
    ) -> Result<(), Stop> {
        self.inside(format!(".{variant}"), value)
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Seq<'a>, Stop> {
        Ok(Seq {
            walker: self,
            index: 0,
        })
    }
    fn serialize_tuple(self, _: usize) -> Result<Seq<'a>, Stop> {
        self.serialize_seq(None)
    }
    fn serialize_tuple_struct(self, _: &'static str, _: usize) -> Result<Seq<'a>, Stop> {
        self.serialize_seq(None)
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Seq<'a>, Stop> {
        self.serialize_seq(None)
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Map<'a>, Stop> {
        Ok(Map {
            walker: self,
            key: String::new(),
        })
    }
    fn serialize_struct(self, _: &'static str, _: usize) -> Result<&'a mut Walker, Stop> {
        Ok(self)
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<&'a mut Walker, Stop> {
        Ok(self)
    }
}

/// A sequence being walked: elements are `[i]`.
struct Seq<'a> {
    walker: &'a mut Walker,
    index: usize,
}

impl Seq<'_> {
    fn element<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Stop> {
        let step = format!("[{}]", self.index);
        self.index += 1;
        self.walker.inside(step, value)
    }
}

macro_rules! seq_impl {
    ($($tr:ident :: $method:ident),*) => {
        $(impl ser::$tr for Seq<'_> {
            type Ok = ();
            type Error = Stop;
            fn $method<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Stop> {
                self.element(value)
            }
            fn end(self) -> Result<(), Stop> {
                Ok(())
            }
        })*
    };
}
seq_impl!(
    SerializeSeq::serialize_element,
    SerializeTuple::serialize_element,
    SerializeTupleStruct::serialize_field,
    SerializeTupleVariant::serialize_field
);

/// A map being walked: a value is `.key` (a string or number key as written).
struct Map<'a> {
    walker: &'a mut Walker,
    key: String,
}

impl ser::SerializeMap for Map<'_> {
    type Ok = ();
    type Error = Stop;
    fn serialize_key<T: Serialize + ?Sized>(&mut self, key: &T) -> Result<(), Stop> {
        self.key = serde_json::to_value(key)
            .ok()
            .map(|k| match k {
                serde_json::Value::String(s) => s,
                other => other.to_string(),
            })
            .unwrap_or_default();
        Ok(())
    }
    fn serialize_value<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Stop> {
        let step = format!(".{}", self.key);
        self.walker.inside(step, value)
    }
    fn end(self) -> Result<(), Stop> {
        Ok(())
    }
}

macro_rules! struct_impl {
    ($($tr:ident),*) => {
        $(impl ser::$tr for &mut Walker {
            type Ok = ();
            type Error = Stop;
            fn serialize_field<T: Serialize + ?Sized>(
                &mut self,
                key: &'static str,
                value: &T,
            ) -> Result<(), Stop> {
                self.inside(format!(".{key}"), value)
            }
            fn end(self) -> Result<(), Stop> {
                Ok(())
            }
        })*
    };
}
struct_impl!(SerializeStruct, SerializeStructVariant);

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Serialize;
    use std::collections::BTreeMap;

    #[derive(Serialize)]
    struct Band {
        fc_hz: f64,
        rms: f64,
    }

    #[derive(Serialize)]
    struct Report {
        n: u64,
        name: String,
        missing: Option<f64>,
        bands: Vec<Band>,
        extra: BTreeMap<String, f64>,
    }

    fn report(rms: f64, extra: f64) -> Report {
        Report {
            n: 3,
            name: "x".into(),
            missing: None,
            bands: vec![
                Band {
                    fc_hz: 1.0,
                    rms: 0.5,
                },
                Band { fc_hz: 1.25, rms },
            ],
            extra: [("mtvv".to_string(), extra)].into_iter().collect(),
        }
    }

    use trackride_core::{StationRecords, StationState};

    /// The paper tank: 14 stations, 17 degrees of freedom, 34 states.
    const STATIONS: usize = 14;
    const DOF: usize = 17;
    const STATE: usize = 34;

    /// Feeds `samples` samples at 100 Hz, the one at `bad_at` with `poison` applied.
    fn watch(
        bad_at: usize,
        poison: impl Fn(&mut [f64; STATE], &mut [StationState; STATIONS]),
    ) -> FiniteWatch {
        let mut w = FiniteWatch::default();
        for i in 0..10 {
            let mut state = [0.01; STATE];
            let acc = [0.5; DOF];
            let mut each = [StationState {
                arm_angle_rad: 0.4,
                contact_force_n: 3e4,
                gas_gauge_pressure_pa: 8e6,
                ..Default::default()
            }; STATIONS];
            if i == bad_at {
                poison(&mut state, &mut each);
            }
            let mut st = StationRecords::new(STATIONS);
            for (k, s) in each.into_iter().enumerate() {
                st.set(k, s);
            }
            w.observe(&Sample {
                t_s: i as f64 / 100.0,
                distance_m: i as f64 * 0.1,
                speed_m_s: 10.0,
                longitudinal_acc_m_s2: 0.0,
                state: &state,
                accelerations: &acc,
                driver_acc_m_s2: 0.3,
                driver_disp_m: 0.0,
                stations: &st,
                road_m: &[0.0; STATIONS],
            });
        }
        w
    }

    #[test]
    fn the_first_non_finite_sample_is_named_by_time_channel_and_station() {
        assert_eq!(watch(usize::MAX, |_, _| {}).check(), Ok(()));
        let half = STATIONS / 2;
        let e = watch(4, |_, st| st[half + 2].contact_force_n = f64::INFINITY)
            .check()
            .unwrap_err();
        assert_eq!((e.channel, e.station.as_deref()), ("pad force", Some("R3")));
        assert_eq!(
            e.to_string(),
            "the run produced a non-finite pad force (inf) at station R3 at t = 0.0400 s"
        );
        let e = watch(7, |q, _| q[1] = f64::NAN).check().unwrap_err();
        assert_eq!((e.channel, e.station), ("pitch", None));
        assert_eq!(e.t_s, 0.07);
    }

    #[test]
    fn a_non_finite_field_is_named_by_its_path() {
        assert_eq!(check(&report(0.2, 1.0), "summary"), Ok(()));
        let e = check(&report(f64::NAN, 1.0), "comfort").unwrap_err();
        assert_eq!(e.path, "comfort.bands[1].rms");
        assert!(e.value.is_nan());
        let e = check(&report(0.2, f64::INFINITY), "comfort").unwrap_err();
        assert_eq!(
            e.to_string(),
            "`comfort.extra.mtvv` is not a finite number (inf)"
        );
        let v = serde_json::json!({ "a": [1.0, 2.0], "b": null });
        assert_eq!(check(&v, "json"), Ok(()));
    }
}
