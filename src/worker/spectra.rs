//! A swept point's spectra, of F and of p, taken in the worker from the
//! samples its own measurement took: the explorer's waterfall row and its
//! spectrum panel at that ω, and `hypoid waterfall`'s row, are one value.

use hypoid_core::spectrum::{Signal, Spectrum};
use hypoid_core::waterfall::{TOP_ORDER, sampled_spectrum};
use hypoid_core::{Params, Steady, SweepPoint, SweepSettings};
use std::sync::Arc;

/// Both signals' spectra of one point, orders up to [`TOP_ORDER`].
#[derive(Clone, Debug, PartialEq)]
pub struct Spectra {
    pub force: Spectrum,
    pub displacement: Spectrum,
}

impl Spectra {
    /// The point's spectra from its samples (or, for a solved point
    /// without them, the core's safeguard, a trace); `None` for a failed
    /// point. Shared: a chaotic point holds 6 × 32 lines a signal.
    pub fn of(
        params: &Params,
        settings: &SweepSettings,
        point: &SweepPoint,
        steady: Option<&Steady>,
    ) -> Option<Arc<Spectra>> {
        let of = |signal| sampled_spectrum(params, settings, (point, steady), (signal, TOP_ORDER));
        Some(Arc::new(Spectra {
            force: of(Signal::Force)?,
            displacement: of(Signal::Displacement)?,
        }))
    }

    pub fn get(&self, signal: Signal) -> &Spectrum {
        match signal {
            Signal::Force => &self.force,
            Signal::Displacement => &self.displacement,
        }
    }
}
