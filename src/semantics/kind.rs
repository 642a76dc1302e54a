//! The two kinds of acceleration (A3): [`Spatial`] and [`Classical`].

use super::relation::AccelKindId;
use super::tags::Marker;

mod sealed {
    #[diagnostic::on_unimplemented(
        message = "A3/G4: `{Self}` is not an acceleration kind: Spatial and Classical are the only two",
        label = "not an acceleration kind",
        note = "use Spatial (the RNEA's) or Classical (a point's); convert with to_classical()/to_spatial()"
    )]
    pub trait Sealed {}
}

/// The kind of an acceleration: [`Spatial`] or [`Classical`] (sealed).
pub trait AccelKind: Marker + sealed::Sealed {
    /// The kind as a runtime value.
    const KIND: AccelKindId;
}

/// Spatial acceleration (Featherstone): the time derivative of the twist field, taken
/// at a point fixed in the reference body. Shifts point like a twist; composes with the
/// coupling term `v × vJ` (A1). The kind the RNEA uses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Spatial;

/// Classical acceleration: the angular acceleration and the acceleration of the
/// material point at the reference point. Differs from spatial by `ω × v` (A3).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Classical;

impl Marker for Spatial {
    const NAME: &'static str = "spatial";
}
impl Marker for Classical {
    const NAME: &'static str = "classical";
}
impl sealed::Sealed for Spatial {}
impl sealed::Sealed for Classical {}
impl AccelKind for Spatial {
    const KIND: AccelKindId = AccelKindId::Spatial;
}
impl AccelKind for Classical {
    const KIND: AccelKindId = AccelKindId::Classical;
}
