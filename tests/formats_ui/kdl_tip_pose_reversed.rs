//! The KDL reading: an inertia in a segment's tip frame must be moved into the link
//! frame by the pose of the tip *in the link*; the reversed pose does not compile.
use semdyn::model::roles::{AttachedFrame, LinkInertia, ThisLink};
use semdyn::semantics::{Inertia, InertiaCoords, Pose, PoseCoords};

fn main() {
    let in_tip: Inertia<ThisLink, AttachedFrame, AttachedFrame> =
        Inertia::assume_from_raw(InertiaCoords::zero());
    let tip_in_link: Pose<AttachedFrame, ThisLink> = Pose::assume_from_raw(PoseCoords::identity());
    let _ok: LinkInertia = in_tip.transform_by(&tip_in_link);
    let _: LinkInertia = in_tip.transform_by(&tip_in_link.inverse());
}
