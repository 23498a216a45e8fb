//! A map asked for (a case, its y axis, the sweep settings of every row)
//! resolved into a [`Map`], checked in the order the CLI always checked
//! it, each refusal saying which part of the request is at fault so that
//! the CLI words it by flag and Python by keyword.

use super::{Axis, Map};
use crate::preset::Preset;
use crate::sweep::SweepSettings;
use crate::units::Scales;
use crate::violation::Violation;

/// Why a map request was refused, by the part at fault.
#[derive(Debug)]
pub enum MapError<E> {
    /// The y parameter cannot be set in this preset (derived from its gear
    /// section).
    Unsettable(Violation),
    /// The settings (or units) the caller builds, refused in its words.
    Settings(E),
    /// The y axis is not valid for the case.
    Axis(Vec<Violation>),
    /// The settings' grid or the size of the map.
    Map(Vec<Violation>),
}

impl Map {
    /// The map of `y` over the case `preset` (loaded as `name`), each row
    /// swept with the settings (and SI scales) `settings` gives for the
    /// preset: y settable, then the settings, then the axis, then the map.
    pub fn resolve<E>(
        name: &str,
        preset: Preset,
        y: Axis,
        settings: impl FnOnce(&Preset) -> Result<(SweepSettings, Option<Scales>), E>,
    ) -> Result<Map, MapError<E>> {
        preset.settable(y.param).map_err(MapError::Unsettable)?;
        let (settings, units) = settings(&preset).map_err(MapError::Settings)?;
        let title = if preset.title.is_empty() {
            name.to_string()
        } else {
            preset.title.clone()
        };
        let map = Map {
            title,
            params: preset.params,
            settings,
            y,
            units,
        };
        map.y.validate(&map.params).map_err(MapError::Axis)?;
        map.validate().map_err(MapError::Map)?;
        Ok(map)
    }
}
