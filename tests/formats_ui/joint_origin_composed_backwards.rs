//! Placing a joint's child in the parent body: `parent_in_body · origin`, matrix
//! order. Composing the other way round does not chain.
use semdyn::model::roles::{MergedLink, SourceLink, ThisLink};
use semdyn::semantics::{Pose, PoseCoords};

fn main() {
    let parent_in_body: Pose<SourceLink, ThisLink> = Pose::assume_from_raw(PoseCoords::identity());
    let origin: Pose<MergedLink, SourceLink> = Pose::assume_from_raw(PoseCoords::identity());
    let _ok: Pose<MergedLink, ThisLink> = parent_in_body.compose(&origin);
    let _ = origin.compose(&parent_in_body);
}
