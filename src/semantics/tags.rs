//! Tag kinds: points, bases, bodies, frames and wrench sources, as zero-sized markers.
//!
//! A *tag* names one of the things a geometric relation is about (De Laet et al. 2013):
//!
//! | kind | De Laet | what it is |
//! |---|---|---|
//! | [`Point`] | `e` | a geometric point |
//! | [`Basis`] | `[e]` | an orientation frame; used for coordinates it is the basis `[r]` |
//! | [`Body`] | `C` | a rigid body |
//! | [`Frame`] | `{e}` | a point plus a basis on a body: origin `e`, axes `[e]` |
//! | [`Source`] | — | who exerts a wrench: a [`Body`], or [`Net`] for a resultant |
//!
//! Every marker has a `const NAME` and, per kind, a `const ID` (a [`TagId`]) and a
//! `const TAG` (the runtime handle the checked twin uses). A tag's runtime identity is
//! its kind plus its name: the typed marker `Link1` named `"link1"` and the name
//! `"link1"` interned at runtime by [`Names`](crate::checked::Names) are the same tag,
//! which is what lets a model loaded at runtime cross into the typed world
//! (`try_typed`). Give markers of different robots different names.
//!
//! Declare markers with [`tags!`](crate::tags) (rule G4). The kind traits are sealed and
//! implemented by semdyn for every declaration, so `ID` and `TAG` always derive from the
//! name; a declaration is itself an `unsafe` assertion (the macro writes it), a body is
//! inertial only when declared so with `unsafe inertial body`, and the runtime name
//! `"world"` belongs to [`World`](crate::semantics::World) alone.

use core::any::TypeId;
use core::fmt;
use core::hash::{Hash, Hasher};

/// The kind of a semantic tag.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum TagKind {
    /// A geometric point (`e`).
    Point,
    /// An orientation frame used as coordinate basis (`[e]`).
    Basis,
    /// A rigid body (`C`).
    Body,
    /// A frame `{e}`: origin point, axes, body.
    Frame,
    /// A wrench source that is not a body ([`Net`]).
    Source,
}

impl TagKind {
    /// The kind's lower-case name, as used in messages.
    pub const fn name(self) -> &'static str {
        match self {
            TagKind::Point => "point",
            TagKind::Basis => "basis",
            TagKind::Body => "body",
            TagKind::Frame => "frame",
            TagKind::Source => "source",
        }
    }

    const fn code(self) -> u8 {
        match self {
            TagKind::Point => 1,
            TagKind::Basis => 2,
            TagKind::Body => 3,
            TagKind::Frame => 4,
            TagKind::Source => 5,
        }
    }
}

/// The 64-bit identity of a tag: the FNV-1a hash of its kind and name.
///
/// Computed at compile time for typed markers and at interning time for runtime
/// names, so both worlds agree without coordination. The
/// [`Names`](crate::checked::Names) registry rejects the (astronomically unlikely)
/// case of two different names with one ID.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct TagId(u64);

impl TagId {
    /// The identity of the tag of `kind` named `name`.
    pub const fn of(kind: TagKind, name: &str) -> TagId {
        const OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
        const PRIME: u64 = 0x0000_0100_0000_01b3;
        let bytes = name.as_bytes();
        let mut hash = (OFFSET ^ kind.code() as u64).wrapping_mul(PRIME);
        let mut i = 0;
        while i < bytes.len() {
            hash = (hash ^ bytes[i] as u64).wrapping_mul(PRIME);
            i += 1;
        }
        TagId(hash)
    }

    /// The raw 64-bit value.
    pub const fn get(self) -> u64 {
        self.0
    }
}

/// The marker type a typed tag was declared by: its `TypeId` and its Rust name, as
/// functions (a `TypeId` cannot be computed in a constant).
#[derive(Clone, Copy)]
pub struct MarkerType {
    type_id: fn() -> TypeId,
    type_name: fn() -> &'static str,
}

impl MarkerType {
    /// The marker type `M`.
    pub const fn of<M: 'static>() -> MarkerType {
        MarkerType {
            type_id: TypeId::of::<M>,
            type_name: core::any::type_name::<M>,
        }
    }

    /// The type's identity.
    pub fn type_id(self) -> TypeId {
        (self.type_id)()
    }

    /// The type's Rust name (for messages).
    pub fn type_name(self) -> &'static str {
        (self.type_name)()
    }
}

impl PartialEq for MarkerType {
    fn eq(&self, other: &MarkerType) -> bool {
        self.type_id() == other.type_id()
    }
}

impl Eq for MarkerType {}

impl Hash for MarkerType {
    fn hash<H: Hasher>(&self, state: &mut H) {
        self.type_id().hash(state);
    }
}

impl fmt::Debug for MarkerType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.type_name())
    }
}

/// Everything known about one tag: identity, kind, name, for bodies whether the body
/// is an inertial reference, and for a typed marker's tag the marker type.
#[derive(Debug, PartialEq, Eq, Hash)]
pub struct TagInfo {
    id: TagId,
    kind: TagKind,
    name: &'static str,
    inertial: bool,
    marker: Option<MarkerType>,
}

impl TagInfo {
    /// A runtime tag (interned by [`Names`](crate::checked::Names)): no marker type.
    pub(crate) const fn new(kind: TagKind, name: &'static str, inertial: bool) -> TagInfo {
        TagInfo {
            id: TagId::of(kind, name),
            kind,
            name,
            inertial,
            marker: None,
        }
    }

    /// The tag of the typed marker `M`.
    pub(crate) const fn typed<M: 'static>(
        kind: TagKind,
        name: &'static str,
        inertial: bool,
    ) -> TagInfo {
        TagInfo {
            id: TagId::of(kind, name),
            kind,
            name,
            inertial,
            marker: Some(MarkerType::of::<M>()),
        }
    }
}

/// A runtime tag handle: a pointer to interned [`TagInfo`], 8 bytes, `Copy`.
///
/// Tags compare by [`TagId`] (and, for bodies, the inertial assertion) and hash by
/// [`TagId`], so the same name interned twice (or once by a typed marker and once at
/// runtime) is one tag.
#[derive(Clone, Copy)]
pub struct Tag(&'static TagInfo);

impl Tag {
    pub(crate) const fn from_info(info: &'static TagInfo) -> Tag {
        Tag(info)
    }

    pub(crate) const fn info(self) -> &'static TagInfo {
        self.0
    }

    /// The tag's identity.
    pub const fn id(self) -> TagId {
        self.0.id
    }

    /// The tag's kind.
    pub const fn kind(self) -> TagKind {
        self.0.kind
    }

    /// The tag's name.
    pub const fn name(self) -> &'static str {
        self.0.name
    }

    /// Whether this is a body tag asserted to be an inertial reference.
    pub const fn is_inertial(self) -> bool {
        self.0.inertial
    }

    /// The marker type that declared this tag, for a tag that came from the typed world
    /// (`erase()`, a marker's `TAG`); `None` for a name interned at runtime.
    pub const fn marker(self) -> Option<MarkerType> {
        self.0.marker
    }
}

impl PartialEq for Tag {
    /// Same kind and name (the ID), for bodies the same inertial assertion (a moving
    /// body named like an inertial one is another tag), and the same marker type: two
    /// typed tags of one name from two marker types are two tags, and a runtime tag
    /// (no marker) is the typed tag of its name only if that marker type owns the name
    /// (or no marker type has claimed it yet, G4).
    #[inline]
    fn eq(&self, other: &Tag) -> bool {
        core::ptr::eq(self.0, other.0)
            || (self.0.id == other.0.id
                && self.0.inertial == other.0.inertial
                && match (self.0.marker, other.0.marker) {
                    (Some(a), Some(b)) => a == b,
                    (Some(m), None) | (None, Some(m)) => {
                        owners::owner(self.kind(), self.name()).is_none_or(|o| o == m)
                    }
                    (None, None) => true,
                })
    }
}

/// Which marker type owns each runtime name (G4): the first marker type whose value
/// crosses to the checked world with a name (`erase()`, `try_typed()`) owns it, and
/// `"world"` is [`World`](crate::semantics::World)'s from the start. A runtime name is
/// then the tag of its owner only, so no value changes marker type by way of the
/// checked world.
pub(crate) mod owners {
    use std::collections::HashMap;
    use std::sync::Mutex;

    use super::{MarkerType, TagKind, decl};

    type Owners = HashMap<(TagKind, &'static str), MarkerType>;

    static OWNERS: Mutex<Option<Owners>> = Mutex::new(None);

    fn with<R>(f: impl FnOnce(&mut Owners) -> R) -> R {
        let mut guard = OWNERS
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        let owners = guard.get_or_insert_with(|| {
            let world = MarkerType::of::<crate::semantics::World>();
            [
                TagKind::Point,
                TagKind::Basis,
                TagKind::Body,
                TagKind::Frame,
            ]
            .into_iter()
            .map(|k| ((k, decl::RESERVED), world))
            .collect()
        });
        f(owners)
    }

    /// Claims `name` of `kind` for `marker`: `Err(owner)` if another marker type owns
    /// it.
    pub(crate) fn claim(
        kind: TagKind,
        name: &'static str,
        marker: MarkerType,
    ) -> Result<(), MarkerType> {
        let owner = with(|o| *o.entry((kind, name)).or_insert(marker));
        if owner == marker { Ok(()) } else { Err(owner) }
    }

    /// The marker type that owns `name` of `kind`, if one has claimed it.
    pub(crate) fn owner(kind: TagKind, name: &str) -> Option<MarkerType> {
        with(|o| o.get(&(kind, name)).copied())
    }
}

impl Eq for Tag {}

impl Hash for Tag {
    fn hash<H: Hasher>(&self, state: &mut H) {
        self.0.id.hash(state);
    }
}

impl fmt::Debug for Tag {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}", self.kind().name(), self.name())
    }
}

impl fmt::Display for Tag {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

macro_rules! kind_ids {
    ($($(#[$m:meta])* $name:ident => $kind:ident;)*) => {$(
        $(#[$m])*
        #[derive(Clone, Copy, PartialEq, Eq, Hash)]
        pub struct $name(Tag);

        impl $name {
            /// The underlying tag.
            pub const fn tag(self) -> Tag {
                self.0
            }

            /// The tag's name.
            pub const fn name(self) -> &'static str {
                self.0.name()
            }

            /// The tag's identity.
            pub const fn id(self) -> TagId {
                self.0.id()
            }

            pub(crate) const fn from_info(info: &'static TagInfo) -> Self {
                $name(Tag::from_info(info))
            }
        }

        impl fmt::Debug for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                fmt::Debug::fmt(&self.0, f)
            }
        }

        impl fmt::Display for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.0.name())
            }
        }

        impl From<$name> for Tag {
            fn from(id: $name) -> Tag {
                id.0
            }
        }
    )*};
}

kind_ids! {
    /// The runtime tag of a point.
    PointId => Point;
    /// The runtime tag of a basis.
    BasisId => Basis;
    /// The runtime tag of a body.
    BodyId => Body;
}

impl BodyId {
    /// Whether the body is asserted to be an inertial reference (see [`Inertial`]).
    pub const fn is_inertial(self) -> bool {
        self.0.is_inertial()
    }
}

/// The runtime tag of a wrench source: a body, or [`Net`] (the resultant of all).
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
pub struct SourceId(Tag);

impl SourceId {
    /// The source "net": the resultant wrench of every source.
    pub const NET: SourceId = SourceId(Tag::from_info(&TagInfo::typed::<Net>(
        TagKind::Source,
        "net",
        false,
    )));

    /// The source "partial": a sum of some of the wrenches on a body, not the resultant.
    pub const PARTIAL: SourceId = SourceId(Tag::from_info(&TagInfo::typed::<Partial>(
        TagKind::Source,
        "partial",
        false,
    )));

    /// The source that is this body.
    pub const fn body(body: BodyId) -> SourceId {
        SourceId(body.0)
    }

    /// The body, unless this is [`SourceId::NET`] or [`SourceId::PARTIAL`].
    pub fn as_body(self) -> Option<BodyId> {
        (self.0.kind() == TagKind::Body).then_some(BodyId(self.0))
    }

    /// The underlying tag.
    pub const fn tag(self) -> Tag {
        self.0
    }

    /// The source's name (`"net"`, `"partial"` for [`SourceId::NET`], [`SourceId::PARTIAL`]).
    pub const fn name(self) -> &'static str {
        self.0.name()
    }
}

impl fmt::Debug for SourceId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(&self.0, f)
    }
}

impl fmt::Display for SourceId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.0.name())
    }
}

impl From<SourceId> for Tag {
    fn from(id: SourceId) -> Tag {
        id.0
    }
}

/// What is known about one frame: its name tag, origin, axes and body.
#[derive(Debug, PartialEq, Eq, Hash)]
pub struct FrameInfo {
    name: Tag,
    origin: PointId,
    axes: BasisId,
    body: BodyId,
}

impl FrameInfo {
    pub(crate) const fn new(name: Tag, origin: PointId, axes: BasisId, body: BodyId) -> Self {
        FrameInfo {
            name,
            origin,
            axes,
            body,
        }
    }
}

/// The runtime tag of a frame `{e}`: its name plus its origin, axes and body.
///
/// A pointer to interned [`FrameInfo`], 8 bytes. Frames compare by all four parts.
#[derive(Clone, Copy)]
pub struct FrameId(&'static FrameInfo);

impl PartialEq for FrameId {
    #[inline]
    fn eq(&self, other: &FrameId) -> bool {
        core::ptr::eq(self.0, other.0) || self.0 == other.0
    }
}

impl Eq for FrameId {}

impl Hash for FrameId {
    fn hash<H: Hasher>(&self, state: &mut H) {
        self.0.name.hash(state);
    }
}

impl FrameId {
    pub(crate) const fn from_info(info: &'static FrameInfo) -> Self {
        FrameId(info)
    }

    pub(crate) fn has_info(self, info: &FrameInfo) -> bool {
        self.0 == info
    }

    /// The frame's own name tag.
    pub const fn tag(self) -> Tag {
        self.0.name
    }

    /// The frame's name.
    pub const fn name(self) -> &'static str {
        self.0.name.name()
    }

    /// The frame's origin point.
    pub const fn origin(self) -> PointId {
        self.0.origin
    }

    /// The frame's axes.
    pub const fn axes(self) -> BasisId {
        self.0.axes
    }

    /// The body the frame is fixed to.
    pub const fn body(self) -> BodyId {
        self.0.body
    }
}

impl fmt::Debug for FrameId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "frame:{}(origin {}, axes {}, on {})",
            self.name(),
            self.origin(),
            self.axes(),
            self.body()
        )
    }
}

impl fmt::Display for FrameId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl From<FrameId> for Tag {
    fn from(id: FrameId) -> Tag {
        id.0.name
    }
}

/// What every marker has: a name. Implemented by [`tags!`](crate::tags).
///
/// A `Marker` alone is no tag: the kind traits ([`Point`], [`Basis`], [`Body`],
/// [`Frame`]) need the declaration `tags!` writes (rule G4).
pub trait Marker:
    Copy + Default + fmt::Debug + PartialEq + Eq + Hash + Send + Sync + 'static
{
    /// The tag's name, as shown in messages and used as its runtime identity.
    const NAME: &'static str;
}

/// The declarations behind the kind traits, written by [`tags!`](crate::tags) (rule G4).
///
/// A marker declares what it is here; the kind traits ([`Point`], [`Basis`], [`Body`],
/// [`Frame`]) are implemented for every declaration by semdyn itself, with their `ID`
/// and `TAG` derived from the name. Every declaration rests on [`Declared`](decl::Declared), an
/// `unsafe` trait: writing one by hand asserts what the macro would have checked (a
/// name of its own, not `"world"`; a body inertial only if it truly is one).
#[doc(hidden)]
#[allow(unsafe_code)]
pub mod decl {
    use super::Marker;

    /// The assertion every declaration rests on: this marker was declared as
    /// [`tags!`](crate::tags) declares one.
    ///
    /// # Safety
    ///
    /// Not a memory-safety contract. Implementing it by hand asserts that the marker's
    /// name is its own (no other marker type uses it, and it is not `"world"`), and that
    /// its kind declarations ([`PointDecl`], [`BodyDecl`]…) say what the marker is. A
    /// false assertion lets wrong relations through every check.
    #[diagnostic::on_unimplemented(
        message = "G4: `{Self}` is not a declared tag: markers are declared with semdyn::tags!",
        label = "not declared with semdyn::tags!",
        note = "declare it with `semdyn::tags! {{ point {Self}; }}` (or basis, body, frame, link); hand-written declarations are unsafe assertions"
    )]
    pub unsafe trait Declared: Marker {
        /// What the declaration makes the marker, once: a point, a basis, a body
        /// (moving or inertial), a frame or a link. The kind declarations below must
        /// agree with it.
        type Kind: Kind;
    }

    /// Declares a point (only for a marker [`Declared`] one: a point, a frame with its
    /// own origin, a link).
    pub trait PointDecl: Declared
    where
        <Self as Declared>::Kind: MakesPoint,
    {
    }

    /// Declares a basis (only for a marker [`Declared`] one).
    pub trait BasisDecl: Declared
    where
        <Self as Declared>::Kind: MakesBasis,
    {
    }

    /// Declares a body: moving ([`Moving`]) or an inertial reference
    /// ([`InertialReference`], only for a marker declared `unsafe inertial body`).
    pub trait BodyDecl: Declared
    where
        <Self as Declared>::Kind: MakesBody<Self::Motion>,
    {
        /// Whether the body moves or is an inertial reference.
        type Motion: BodyMotion;
    }

    /// Declares a frame: its origin, axes and body (only for a marker [`Declared`]
    /// one).
    pub trait FrameDecl: Declared
    where
        <Self as Declared>::Kind: MakesFrame,
    {
        /// The frame's origin.
        type Origin: super::Point;
        /// The frame's axes.
        type Axes: super::Basis;
        /// The body the frame is fixed to.
        type Body: super::Body;
    }

    /// What a declaration makes a marker (sealed: the kinds below).
    pub trait Kind: kind_seal::Seal {}

    mod kind_seal {
        pub trait Seal {}
    }

    macro_rules! kinds {
        ($($(#[$m:meta])* $name:ident: $($makes:ident)*;)*) => {$(
            $(#[$m])*
            #[derive(Debug)]
            pub enum $name {}
            impl kind_seal::Seal for $name {}
            impl Kind for $name {}
            $(kinds!(@makes $makes $name);)*
        )*};
        (@makes Point $name:ident) => { impl MakesPoint for $name {} };
        (@makes Basis $name:ident) => { impl MakesBasis for $name {} };
        (@makes Frame $name:ident) => { impl MakesFrame for $name {} };
        (@makes Moving $name:ident) => { impl MakesBody<Moving> for $name {} };
        (@makes Inertial $name:ident) => { impl MakesBody<InertialReference> for $name {} };
    }

    kinds! {
        /// `point P`.
        PointDeclaration: Point;
        /// `basis B`.
        BasisDeclaration: Basis;
        /// `body B`.
        BodyDeclaration: Moving;
        /// `unsafe inertial body B`.
        InertialBodyDeclaration: Inertial;
        /// `frame F on B`: its own origin and axes.
        FrameDeclaration: Point Basis Frame;
        /// `frame F: origin O, axes A, body B`.
        FrameOfPartsDeclaration: Frame;
        /// `link L`: a moving body with its own frame.
        LinkDeclaration: Moving Point Basis Frame;
        /// [`World`](crate::semantics::World): the inertial body with its frame.
        WorldDeclaration: Inertial Point Basis Frame;
    }

    /// A declaration that makes a point.
    #[diagnostic::on_unimplemented(
        message = "G4: a marker declared as `{Self}` is no point: a declaration says once what a marker is",
        label = "declared otherwise",
        note = "declare the marker once with everything it is (semdyn::tags! {{ point P; }}, or a frame or link)"
    )]
    pub trait MakesPoint: Kind {}
    /// A declaration that makes a basis.
    #[diagnostic::on_unimplemented(
        message = "G4: a marker declared as `{Self}` is no basis: a declaration says once what a marker is",
        label = "declared otherwise",
        note = "declare the marker once with everything it is (semdyn::tags! {{ basis B; }}, or a frame or link)"
    )]
    pub trait MakesBasis: Kind {}
    /// A declaration that makes a frame.
    #[diagnostic::on_unimplemented(
        message = "G4: a marker declared as `{Self}` is no frame: a declaration says once what a marker is",
        label = "declared otherwise",
        note = "declare the marker once with everything it is (semdyn::tags! {{ frame F on B; }}, or a link)"
    )]
    pub trait MakesFrame: Kind {}
    /// A declaration that makes a body moving as `M` says.
    #[diagnostic::on_unimplemented(
        message = "I1/G4: a marker declared as `{Self}` is no body that moves as `{M}`: only `unsafe inertial body` (and World) is an inertial reference",
        label = "declared otherwise",
        note = "declare the marker once with everything it is: semdyn::tags! {{ body B; }} (moving) or {{ unsafe inertial body B; }} (an asserted inertial reference)"
    )]
    pub trait MakesBody<M: BodyMotion>: Kind {}

    mod seal {
        pub trait Seal {}
        impl Seal for super::Moving {}
        impl Seal for super::InertialReference {}
        impl Seal for super::ByBody {}
        impl Seal for super::ByNet {}
        impl Seal for super::ByPartial {}
    }

    /// Who a wrench source is (sealed): a body, the resultant, or a partial sum.
    pub trait SourceRole: seal::Seal {}

    /// A wrench source's role (implemented by semdyn for bodies, `Net` and `Partial`).
    #[diagnostic::on_unimplemented(
        message = "G4: `{Self}` is not a wrench source: a source is a declared body, `Net` (the resultant) or `Partial` (a partial sum)",
        label = "not a wrench source",
        note = "declare the body with semdyn::tags!; sources cannot be declared by hand"
    )]
    pub trait Sourced {
        /// The role.
        type Role: SourceRole;
    }

    /// A source that is a body.
    #[derive(Debug)]
    pub enum ByBody {}
    /// The resultant ([`Net`](crate::semantics::Net)).
    #[derive(Debug)]
    pub enum ByNet {}
    /// A partial sum ([`Partial`](crate::semantics::Partial)).
    #[derive(Debug)]
    pub enum ByPartial {}

    impl SourceRole for ByBody {}
    impl SourceRole for ByNet {}
    impl SourceRole for ByPartial {}

    /// The roles whose wrenches superpose: a body's, and partial sums (F1).
    #[diagnostic::on_unimplemented(
        message = "F1: a resultant (a wrench by Net) does not superpose: it comes only from Newton–Euler, and a sum of resultants is none",
        label = "a resultant",
        note = "sum contributions: wrenches by a body, or partial sums (into_partial()); the resultant is inertia.newton_euler(&twist, &acceleration)"
    )]
    pub trait ContributionRole: SourceRole {}
    impl ContributionRole for ByBody {}
    impl ContributionRole for ByPartial {}

    /// How a declared body moves (sealed: [`Moving`] or [`InertialReference`]).
    pub trait BodyMotion: seal::Seal {
        /// Whether the body is an inertial reference.
        const INERTIAL: bool;
    }

    /// A body that moves: every body but one declared `unsafe inertial body`.
    #[derive(Debug)]
    pub enum Moving {}

    /// A body that is an inertial reference (`unsafe inertial body`, and `World`).
    #[derive(Debug)]
    pub enum InertialReference {}

    impl BodyMotion for Moving {
        const INERTIAL: bool = false;
    }

    impl BodyMotion for InertialReference {
        const INERTIAL: bool = true;
    }

    /// The name every marker but [`World`](crate::semantics::World) is refused (G4);
    /// `tags!` checks it at compile time.
    pub const RESERVED: &str = "world";

    /// Fails compilation (as a constant) when `name` is [`RESERVED`].
    pub const fn refuse_reserved(name: &str) {
        let (a, b) = (name.as_bytes(), RESERVED.as_bytes());
        let mut same = a.len() == b.len();
        let mut i = 0;
        while same && i < a.len() {
            same = a[i] == b[i];
            i += 1;
        }
        if same {
            panic!(
                "G4: the runtime name \"world\" is semdyn's World (point, basis, inertial body and frame); give the marker a name of its own, or use World"
            );
        }
    }
}

mod seal {
    use super::decl::{BasisDecl, BodyDecl, FrameDecl, PointDecl};

    #[diagnostic::on_unimplemented(
        message = "G4: `{Self}` is not declared as a point: the kind traits come only from semdyn::tags!",
        label = "not a declared point",
        note = "declare it with `semdyn::tags! {{ point {Self}; }}` (or frame, link)"
    )]
    pub trait PointSeal {}
    impl<T: PointDecl> PointSeal for T where <T as super::decl::Declared>::Kind: super::decl::MakesPoint {}

    #[diagnostic::on_unimplemented(
        message = "G4: `{Self}` is not declared as a basis: the kind traits come only from semdyn::tags!",
        label = "not a declared basis",
        note = "declare it with `semdyn::tags! {{ basis {Self}; }}` (or frame, link)"
    )]
    pub trait BasisSeal {}
    impl<T: BasisDecl> BasisSeal for T where <T as super::decl::Declared>::Kind: super::decl::MakesBasis {}

    #[diagnostic::on_unimplemented(
        message = "G4: `{Self}` is not declared as a body: the kind traits come only from semdyn::tags!",
        label = "not a declared body",
        note = "declare it with `semdyn::tags! {{ body {Self}; }}` (or link; `unsafe inertial body` for an inertial reference)"
    )]
    pub trait BodySeal {}
    impl<T: BodyDecl> BodySeal for T where
        <T as super::decl::Declared>::Kind: super::decl::MakesBody<T::Motion>
    {
    }

    #[diagnostic::on_unimplemented(
        message = "G4: `{Self}` is not declared as a frame: the kind traits come only from semdyn::tags!",
        label = "not a declared frame",
        note = "declare it with `semdyn::tags! {{ frame {Self} on SomeBody; }}` (or link)"
    )]
    pub trait FrameSeal {}
    impl<T: FrameDecl> FrameSeal for T where <T as super::decl::Declared>::Kind: super::decl::MakesFrame {}

    #[diagnostic::on_unimplemented(
        message = "G4: `{Self}` is not a wrench source: a source is a declared body, `Net` (the resultant) or `Partial` (a partial sum)",
        label = "not a wrench source",
        note = "declare the body with semdyn::tags!; sources cannot be declared by hand"
    )]
    pub trait SourceSeal {}
    impl<T: super::Body> SourceSeal for T {}
    impl SourceSeal for super::Net {}
    impl SourceSeal for super::Partial {}

    #[diagnostic::on_unimplemented(
        message = "F1: a wrench exerted by `{Self}` is no contribution to a sum: only wrenches by a body or partial sums are superposed",
        label = "exerted by `{Self}`",
        note = "a resultant (by Net) comes only from Newton–Euler; collect contributions with into_partial()"
    )]
    pub trait ContributionSeal {}
    impl<T: super::Source> ContributionSeal for T where
        <T as super::decl::Sourced>::Role: super::decl::ContributionRole
    {
    }
}

/// A geometric point `e`. Declared with [`tags!`](crate::tags); sealed (G4).
pub trait Point: Marker + seal::PointSeal {
    /// The point's identity.
    const ID: TagId;
    /// The point's runtime tag.
    const TAG: PointId;
}

impl<T: decl::PointDecl> Point for T
where
    <T as decl::Declared>::Kind: decl::MakesPoint,
{
    const ID: TagId = TagId::of(TagKind::Point, T::NAME);
    const TAG: PointId = PointId::from_info(&TagInfo::typed::<T>(TagKind::Point, T::NAME, false));
}

/// An orientation frame `[e]`; as a coordinate basis, De Laet's `[r]`. Declared with
/// [`tags!`](crate::tags); sealed (G4).
pub trait Basis: Marker + seal::BasisSeal {
    /// The basis's identity.
    const ID: TagId;
    /// The basis's runtime tag.
    const TAG: BasisId;
}

impl<T: decl::BasisDecl> Basis for T
where
    <T as decl::Declared>::Kind: decl::MakesBasis,
{
    const ID: TagId = TagId::of(TagKind::Basis, T::NAME);
    const TAG: BasisId = BasisId::from_info(&TagInfo::typed::<T>(TagKind::Basis, T::NAME, false));
}

/// A rigid body `C`. Declared with [`tags!`](crate::tags); sealed (G4).
pub trait Body: Marker + seal::BodySeal {
    /// Whether the body is declared an inertial reference (see
    /// [`Inertial`]); part of its runtime tag.
    const INERTIAL: bool;
    /// The body's identity.
    const ID: TagId;
    /// The body's runtime tag.
    const TAG: BodyId;
}

impl<T: decl::BodyDecl> Body for T
where
    <T as decl::Declared>::Kind: decl::MakesBody<T::Motion>,
{
    const INERTIAL: bool = <T::Motion as decl::BodyMotion>::INERTIAL;
    const ID: TagId = TagId::of(TagKind::Body, T::NAME);
    const TAG: BodyId = BodyId::from_info(&TagInfo::typed::<T>(
        TagKind::Body,
        T::NAME,
        <T::Motion as decl::BodyMotion>::INERTIAL,
    ));
}

mod inertial_seal {
    use crate::semantics::tags::decl::{BodyDecl, InertialReference, Moving};

    #[diagnostic::on_unimplemented(
        message = "I1/F4: `{Self}` is not an inertial body: only a body declared `unsafe inertial body` (and World) is",
        label = "not declared inertial",
        note = "Newton–Euler and power need motion relative to World (or a body declared `semdyn::tags! {{ unsafe inertial body X; }}`)"
    )]
    pub trait InertialSeal {}
    impl<T: BodyDecl> InertialSeal for T
    where
        <T as crate::semantics::tags::decl::Declared>::Kind:
            crate::semantics::tags::decl::MakesBody<T::Motion>,
        T::Motion: InertialMotion,
    {
    }

    /// The motion of a body declared inertial.
    #[diagnostic::on_unimplemented(
        message = "I1/F4: a moving body is not an inertial reference: only a body declared `unsafe inertial body` (and World) is",
        label = "a moving body",
        note = "Newton–Euler and power need motion relative to World (or a body declared `semdyn::tags! {{ unsafe inertial body X; }}`)"
    )]
    pub trait InertialMotion {}
    impl InertialMotion for InertialReference {}
    // The moving declaration is named here only to say it is not inertial.
    const _: fn(Moving) = |m| match m {};
}

/// A body whose frame is an inertial reference (no acceleration, no rotation).
///
/// Newton–Euler (I1) and power (F4) are only valid relative to an inertial body.
/// [`World`](crate::semantics::World) is inertial; declare others with `tags! { unsafe inertial body X; }`. The
/// trait follows from that declaration (sealed): the typed and the checked worlds read
/// the one flag, so they always agree (the macro writes `impl Inertial`, which compiles
/// only for a body so declared).
#[diagnostic::on_unimplemented(
    message = "I1/F4: `{Self}` is not an inertial body: only a body declared `unsafe inertial body` (and World) is",
    label = "not declared inertial",
    note = "Newton–Euler and power need motion relative to World (or a body declared `semdyn::tags! {{ unsafe inertial body X; }}`)"
)]
pub trait Inertial: Body + inertial_seal::InertialSeal {}

/// A frame `{e}`: an origin point, axes, and the body they are fixed to. Declared with
/// [`tags!`](crate::tags); sealed (G4).
///
/// A frame declared with `frame X on B` is its own origin point and its own axes,
/// which reads like De Laet's `{e}` (origin `e`, axes `[e]`).
pub trait Frame: Marker + seal::FrameSeal {
    /// The frame's origin `e`.
    type Origin: Point;
    /// The frame's axes `[e]`.
    type Axes: Basis;
    /// The body the frame is fixed to.
    type Body: Body;
    /// The frame's identity.
    const ID: TagId;
    /// The frame's runtime tag.
    const TAG: FrameId;
}

impl<T: decl::FrameDecl> Frame for T
where
    <T as decl::Declared>::Kind: decl::MakesFrame,
{
    type Origin = <T as decl::FrameDecl>::Origin;
    type Axes = <T as decl::FrameDecl>::Axes;
    type Body = <T as decl::FrameDecl>::Body;
    const ID: TagId = TagId::of(TagKind::Frame, T::NAME);
    const TAG: FrameId = FrameId::from_info(&FrameInfo::new(
        Tag::from_info(&TagInfo::typed::<T>(TagKind::Frame, T::NAME, false)),
        <<T as decl::FrameDecl>::Origin as Point>::TAG,
        <<T as decl::FrameDecl>::Axes as Basis>::TAG,
        <<T as decl::FrameDecl>::Body as Body>::TAG,
    ));
}

/// Who exerts a wrench: any [`Body`], [`Net`] (the resultant) or [`Partial`] (a
/// partial sum). Sealed (G4).
pub trait Source: Marker + seal::SourceSeal + decl::Sourced {
    /// The source's runtime tag.
    const SOURCE: SourceId;
}

impl<B: Body> Source for B {
    const SOURCE: SourceId = SourceId::body(B::TAG);
}

impl<B: Body> decl::Sourced for B {
    type Role = decl::ByBody;
}

/// A source whose wrenches superpose: a body (its wrenches on one body, at one point,
/// in one basis, add up) or [`Partial`] (partial sums add up). Not [`Net`]: a resultant
/// comes only from Newton–Euler, and the sum of two resultants is no resultant (F1).
/// Sealed.
pub trait Contribution: Source + seal::ContributionSeal {}

impl<S: Source + seal::ContributionSeal> Contribution for S {}

/// The source of a resultant wrench: the sum over every source acting on the body.
///
/// A `Wrench<At, On, Net, In>` comes from Newton–Euler
/// ([`Inertia::newton_euler`](crate::semantics::Inertia::newton_euler)). It has no
/// reaction (F5), no zero, and does not superpose (F1): a sum of some wrenches on a
/// body is a [`Partial`] one.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Net;

impl Marker for Net {
    const NAME: &'static str = "net";
}

impl Source for Net {
    const SOURCE: SourceId = SourceId::NET;
}

impl decl::Sourced for Net {
    type Role = decl::ByNet;
}

/// The source of a partial sum: some of the wrenches on a body, gathered
/// ([`Wrench::into_partial`](crate::semantics::Wrench::into_partial)), which is not
/// the resultant (F1).
///
/// The RNEA's backward pass sums every wrench on a body but its parent's (its
/// children's reactions, the environment's pushes) as a `Partial` one, and only the
/// resultant minus that sum is its joint's wrench.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Partial;

impl Marker for Partial {
    const NAME: &'static str = "partial";
}

impl Source for Partial {
    const SOURCE: SourceId = SourceId::PARTIAL;
}

impl decl::Sourced for Partial {
    type Role = decl::ByPartial;
}

/// Declares semantic tag markers: zero-sized types implementing the kind traits.
///
/// ```
/// semdyn::tags! {
///     /// The tool centre point.
///     pub point Tcp = "tcp";
///     pub basis FlangeAxes;
///     pub body Link7 = "link7";
///     /// A frame with its own origin and axes, fixed to `Link7`.
///     pub frame Flange on Link7;
///     /// A frame assembled from other tags.
///     pub frame Tool: origin Tcp, axes FlangeAxes, body Link7;
///     /// A body with its own frame (origin, axes) of the same name: the usual robot link.
///     pub link Link6 = "link6";
/// }
/// use semdyn::semantics::{Frame, Marker, Point};
/// assert_eq!(Tcp::NAME, "tcp");
/// assert_eq!(<Tool as Frame>::TAG.origin(), <Tcp as Point>::TAG);
/// ```
///
/// The forms are `point`, `basis`, `body`, `unsafe inertial body` (asserts that the
/// body is an inertial reference, see [`Inertial`](crate::semantics::Inertial)),
/// `frame X on Body`, `frame X: origin P, axes B, body C`, and `link`. A name string
/// (`= "link7"`) sets the runtime name; the default is the identifier. Give every marker
/// a name of its own: `"world"` is refused at compile time, and `try_typed` refuses a
/// marker whose name another marker type already crossed the boundary with (G4):
///
/// ```compile_fail
/// semdyn::tags! { frame Camera = "world" on semdyn::semantics::World; }
/// ```
///
/// Each declaration is an `unsafe impl` of
/// [`decl::Declared`](crate::semantics::tags::decl::Declared), written by the macro:
/// writing one by hand is the assertion the macro would have checked.
#[macro_export]
macro_rules! tags {
    () => {};
    ($(#[$m:meta])* $v:vis point $name:ident $(= $s:literal)?; $($rest:tt)*) => {
        $crate::__tag_marker!($(#[$m])* $v $name, "point", PointDeclaration $(, $s)?);
        impl $crate::semantics::tags::decl::PointDecl for $name {}
        $crate::tags!($($rest)*);
    };
    ($(#[$m:meta])* $v:vis basis $name:ident $(= $s:literal)?; $($rest:tt)*) => {
        $crate::__tag_marker!($(#[$m])* $v $name, "basis", BasisDeclaration $(, $s)?);
        impl $crate::semantics::tags::decl::BasisDecl for $name {}
        $crate::tags!($($rest)*);
    };
    ($(#[$m:meta])* $v:vis body $name:ident $(= $s:literal)?; $($rest:tt)*) => {
        $crate::__tag_marker!($(#[$m])* $v $name, "body", BodyDeclaration $(, $s)?);
        impl $crate::semantics::tags::decl::BodyDecl for $name {
            type Motion = $crate::semantics::tags::decl::Moving;
        }
        $crate::tags!($($rest)*);
    };
    ($(#[$m:meta])* $v:vis unsafe inertial body $name:ident $(= $s:literal)?; $($rest:tt)*) => {
        $crate::__tag_marker!($(#[$m])* $v $name, "inertial body", InertialBodyDeclaration $(, $s)?);
        // The `unsafe` in the declaration asserts it: the body is an inertial reference.
        impl $crate::semantics::tags::decl::BodyDecl for $name {
            type Motion = $crate::semantics::tags::decl::InertialReference;
        }
        impl $crate::semantics::Inertial for $name {}
        $crate::tags!($($rest)*);
    };
    ($(#[$m:meta])* $v:vis frame $name:ident $(= $s:literal)? on $body:ty; $($rest:tt)*) => {
        $crate::__tag_marker!($(#[$m])* $v $name, "frame", FrameDeclaration $(, $s)?);
        impl $crate::semantics::tags::decl::PointDecl for $name {}
        impl $crate::semantics::tags::decl::BasisDecl for $name {}
        impl $crate::semantics::tags::decl::FrameDecl for $name {
            type Origin = $name;
            type Axes = $name;
            type Body = $body;
        }
        $crate::tags!($($rest)*);
    };
    ($(#[$m:meta])* $v:vis frame $name:ident $(= $s:literal)?: origin $o:ty, axes $a:ty, body $b:ty; $($rest:tt)*) => {
        $crate::__tag_marker!($(#[$m])* $v $name, "frame", FrameOfPartsDeclaration $(, $s)?);
        impl $crate::semantics::tags::decl::FrameDecl for $name {
            type Origin = $o;
            type Axes = $a;
            type Body = $b;
        }
        $crate::tags!($($rest)*);
    };
    ($(#[$m:meta])* $v:vis link $name:ident $(= $s:literal)?; $($rest:tt)*) => {
        $crate::__tag_marker!($(#[$m])* $v $name, "link (body with its own frame)", LinkDeclaration $(, $s)?);
        impl $crate::semantics::tags::decl::BodyDecl for $name {
            type Motion = $crate::semantics::tags::decl::Moving;
        }
        impl $crate::semantics::tags::decl::PointDecl for $name {}
        impl $crate::semantics::tags::decl::BasisDecl for $name {}
        impl $crate::semantics::tags::decl::FrameDecl for $name {
            type Origin = $name;
            type Axes = $name;
            type Body = $name;
        }
        $crate::tags!($($rest)*);
    };
}

/// Implementation detail of [`tags!`](crate::tags): the marker struct, its name, the
/// reserved-name check and the declaration's assertion.
#[doc(hidden)]
#[macro_export]
macro_rules! __tag_marker {
    ($(#[$m:meta])* $v:vis $name:ident, $kind:literal, $decl:ident) => {
        $crate::__tag_marker!($(#[$m])* $v $name, $kind, $decl, stringify!($name));
    };
    ($(#[$m:meta])* $v:vis $name:ident, $kind:literal, $decl:ident, $s:expr) => {
        $(#[$m])*
        #[doc = concat!("\n\nSemantic tag: ", $kind, " `", $s, "` (declared with `semdyn::tags!`).")]
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
        $v struct $name;
        impl $crate::semantics::Marker for $name {
            const NAME: &'static str = $s;
        }
        const _: () = $crate::semantics::tags::decl::refuse_reserved($s);
        // SAFETY: declared by `semdyn::tags!`: the name is checked above, and the kind
        // declarations below are the macro's own.
        unsafe impl $crate::semantics::tags::decl::Declared for $name {
            type Kind = $crate::semantics::tags::decl::$decl;
        }
    };
}
