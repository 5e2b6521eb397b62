//! Spectra of sampled signals: Welch PSD, FFT amplitude spectrum, one-third-octave bands.

mod amplitude;
mod periodogram;
mod third_octave;
mod welch;

pub use amplitude::{Spectrum, amplitude_spectrum};
pub(crate) use periodogram::prepare as prepare_third_octave_bands;
pub(crate) use third_octave::band_index;
pub use third_octave::{Band, third_octave_bands};
pub use welch::{MIN_SEGMENT_LEN, Psd, welch};
