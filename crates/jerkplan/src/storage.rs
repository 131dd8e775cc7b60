//! Storage the planners work in. The core allocates nothing (design §1): a
//! stream plans into memory its caller provides, and a planned path is a
//! view of it. Who owns that memory is a type parameter, as heapless does
//! with `VecInner<T, S>`: one adaptor, not one per owner.
//!
//! - [`StreamStorage<M>`] holds a stream's two windows of way points
//!   (coordinates, requests, the planner's slots and, for a stream with
//!   orientations, quaternions and rotation slots). `M` is the [`Memory`]:
//!   [`Arrays<D, N>`] and [`OrientedArrays<D, N>`] (fixed arrays inside the
//!   value: no heap, sized at compile time), [`Slices`] (the caller's
//!   slices), or, with the `alloc` feature, `Heap` (boxed slices sized
//!   once at run time: what the Python and C bindings use).
//! - With `alloc`, `PlannedPath` owns a planned path's way points and
//!   slots and hands out its [`Path`](crate::path::Path) view.
//!
//! Sizes are checked once, by [`StreamSizes::new`] (dimension × capacity,
//! with a typed error), which every constructor and [`Stream::new`] use.
//!
//! [`Stream::new`]: crate::stream::Stream::new
//!
//! ```
//! use jerkplan::storage::{Slices, StreamSizes, StreamStorage};
//! use jerkplan::path::WaypointPlan;
//! // A stream of 2-D way points, 4 per window, in the caller's memory.
//! let sizes = StreamSizes::new(2, 4, false).unwrap();
//! assert_eq!((sizes.coordinates, sizes.slots), (16, 8));
//! let (mut p, mut t, mut s) = ([0.0; 16], [0.0; 8], [f64::INFINITY; 8]);
//! let mut w = [WaypointPlan::default(); 8];
//! let b = StreamStorage::<Slices>::from_parts(2, 4, &mut p, &mut t, &mut s, &mut w, &mut [], &mut []);
//! assert!(b.is_ok());
//! ```

use crate::error::{Error, Field};
use crate::orientation::RotationPlan;
use crate::path::WaypointPlan;
use crate::stream::{OrientationWindow, StreamBuffers, Window, MAX_STREAM_AXES};
use core::marker::PhantomData;

/// Memory holding a run of `T`s: a fixed array, a caller's slice, or (with
/// `alloc`) a `Vec` or boxed slice. Nested fixed arrays count as their
/// flattened elements.
///
/// ```
/// use jerkplan::storage::Slots;
/// let mut a = [[1.0, 2.0], [3.0, 4.0]];
/// assert_eq!(Slots::<f64>::slots(&a), &[1.0, 2.0, 3.0, 4.0]);
/// Slots::<f64>::slots_mut(&mut a)[3] = 5.0;
/// assert_eq!(a[1][1], 5.0);
/// ```
pub trait Slots<T> {
    /// The elements.
    fn slots(&self) -> &[T];
    /// The elements, to write.
    fn slots_mut(&mut self) -> &mut [T];
}

impl<T> Slots<T> for &mut [T] {
    fn slots(&self) -> &[T] {
        self
    }
    fn slots_mut(&mut self) -> &mut [T] {
        self
    }
}

impl<T, const N: usize> Slots<T> for [T; N] {
    fn slots(&self) -> &[T] {
        self
    }
    fn slots_mut(&mut self) -> &mut [T] {
        self
    }
}

/// Two windows of `N` elements (a fixed storage's per-way-point numbers).
impl<T, const N: usize> Slots<T> for [[T; N]; 2] {
    fn slots(&self) -> &[T] {
        self.as_flattened()
    }
    fn slots_mut(&mut self) -> &mut [T] {
        self.as_flattened_mut()
    }
}

/// Two windows of `N` way points of `D` coordinates.
impl<T, const D: usize, const N: usize> Slots<T> for [[[T; D]; N]; 2] {
    fn slots(&self) -> &[T] {
        self.as_flattened().as_flattened()
    }
    fn slots_mut(&mut self) -> &mut [T] {
        self.as_flattened_mut().as_flattened_mut()
    }
}

#[cfg(feature = "alloc")]
impl<T> Slots<T> for alloc::boxed::Box<[T]> {
    fn slots(&self) -> &[T] {
        self
    }
    fn slots_mut(&mut self) -> &mut [T] {
        self
    }
}

#[cfg(feature = "alloc")]
impl<T> Slots<T> for alloc::vec::Vec<T> {
    fn slots(&self) -> &[T] {
        self
    }
    fn slots_mut(&mut self) -> &mut [T] {
        self
    }
}

/// Who owns a [`StreamStorage`]'s memory: the container of each of its
/// buffers. Implemented by [`Arrays`], [`OrientedArrays`], [`Slices`] and
/// (with `alloc`) `Heap`; never instantiated.
pub trait Memory {
    /// Coordinates of both windows (`2·capacity·dim`).
    type Points: Slots<f64>;
    /// One number per way point of both windows (`2·capacity`): the
    /// requested tightness, the requested speed.
    type PerWaypoint: Slots<f64>;
    /// The path planner's slots (`2·capacity`).
    type Plans: Slots<WaypointPlan>;
    /// Quaternions `(w, x, y, z)` (`2·4·capacity`, or none).
    type Quaternions: Slots<f64>;
    /// The rotation slots (`2·capacity`, or none).
    type Rotations: Slots<RotationPlan>;
    /// The sizes when the types fix them (fixed arrays): the stream's code
    /// then sees compile-time constants (its dimension loops and, without
    /// orientations, no orientation branch at all), as fast as a storage
    /// type of its own. `None`: known at run time only.
    const FIXED: Option<StreamSizes> = None;
}

/// Fixed arrays inside the storage: `N` way points of dimension `D` per
/// window, no orientations.
#[derive(Clone, Copy, Debug)]
pub enum Arrays<const D: usize, const N: usize> {}

impl<const D: usize, const N: usize> Memory for Arrays<D, N> {
    type Points = [[[f64; D]; N]; 2];
    type PerWaypoint = [[f64; N]; 2];
    type Plans = [[WaypointPlan; N]; 2];
    type Quaternions = [f64; 0];
    type Rotations = [RotationPlan; 0];
    const FIXED: Option<StreamSizes> = Some(fixed_sizes(D, N, 0));
}

/// Fixed arrays inside the storage, with orientations: [`Arrays`] plus a
/// quaternion and a rotation slot per way point.
#[derive(Clone, Copy, Debug)]
pub enum OrientedArrays<const D: usize, const N: usize> {}

impl<const D: usize, const N: usize> Memory for OrientedArrays<D, N> {
    type Points = [[[f64; D]; N]; 2];
    type PerWaypoint = [[f64; N]; 2];
    type Plans = [[WaypointPlan; N]; 2];
    type Quaternions = [[[f64; 4]; N]; 2];
    type Rotations = [[RotationPlan; N]; 2];
    const FIXED: Option<StreamSizes> = Some(fixed_sizes(D, N, 8 * N));
}

/// The caller's slices, borrowed for `'a`.
#[derive(Clone, Copy, Debug)]
pub struct Slices<'a>(PhantomData<&'a mut ()>);

impl<'a> Memory for Slices<'a> {
    type Points = &'a mut [f64];
    type PerWaypoint = &'a mut [f64];
    type Plans = &'a mut [WaypointPlan];
    type Quaternions = &'a mut [f64];
    type Rotations = &'a mut [RotationPlan];
}

/// Boxed slices, allocated once by `StreamStorage::<Heap>::new` and never
/// reallocated.
#[cfg(feature = "alloc")]
#[derive(Clone, Copy, Debug)]
pub enum Heap {}

#[cfg(feature = "alloc")]
impl Memory for Heap {
    type Points = alloc::boxed::Box<[f64]>;
    type PerWaypoint = alloc::boxed::Box<[f64]>;
    type Plans = alloc::boxed::Box<[WaypointPlan]>;
    type Quaternions = alloc::boxed::Box<[f64]>;
    type Rotations = alloc::boxed::Box<[RotationPlan]>;
}

/// The lengths of a stream's buffers, validated: the one place that checks
/// dimension × capacity.
///
/// ```
/// use jerkplan::storage::StreamSizes;
/// use jerkplan::Error;
/// let s = StreamSizes::new(3, 16, true).unwrap();
/// assert_eq!((s.coordinates, s.slots, s.quaternions), (96, 32, 128));
/// assert!(StreamSizes::new(0, 16, false).is_err());
/// assert!(StreamSizes::new(3, 1, false).is_err());
/// assert_eq!(
///     StreamSizes::new(16, usize::MAX / 4, false),
///     Err(Error::StorageTooLarge { capacity: usize::MAX / 4, dim: 16 })
/// );
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StreamSizes {
    /// Dimension of the way points, `1..=MAX_STREAM_AXES`.
    pub dim: usize,
    /// Way points per window, at least 2 (a re-plan's start point and one
    /// way point ahead).
    pub capacity: usize,
    /// Coordinates of both windows: `2·capacity·dim`.
    pub coordinates: usize,
    /// Way points of both windows: `2·capacity` (tightness, speeds, plan
    /// slots, rotation slots).
    pub slots: usize,
    /// Quaternion numbers of both windows: `2·4·capacity`, 0 without
    /// orientations.
    pub quaternions: usize,
}

impl StreamSizes {
    /// Checks `dim` (1 to [`MAX_STREAM_AXES`]) and `capacity` (at least 2)
    /// and that every buffer's length fits `usize` (and so can be asked of
    /// an allocator).
    pub fn new(dim: usize, capacity: usize, oriented: bool) -> Result<Self, Error> {
        if dim == 0 || dim > MAX_STREAM_AXES {
            // Named as corewords' stream does: the dimension is the start
            // point's coordinate count, the window's size is `capacity`.
            return Err(Error::WrongLength {
                field: Field::Start,
                expected: MAX_STREAM_AXES,
                actual: dim,
            });
        }
        if capacity < 2 {
            return Err(Error::WrongLength {
                field: Field::Capacity,
                expected: 2,
                actual: capacity,
            });
        }
        let too_large = Error::StorageTooLarge { capacity, dim };
        let slots = capacity.checked_mul(2).ok_or(too_large)?;
        let coordinates = slots.checked_mul(dim).ok_or(too_large)?;
        let quaternions = if oriented {
            slots.checked_mul(4).ok_or(too_large)?
        } else {
            0
        };
        // Every buffer must also be addressable in bytes (`isize::MAX`, the
        // most an allocation or a slice may span).
        let largest = [
            coordinates.checked_mul(size_of::<f64>()),
            quaternions.checked_mul(size_of::<f64>()),
            slots.checked_mul(size_of::<WaypointPlan>()),
            slots.checked_mul(size_of::<RotationPlan>()),
        ];
        if largest
            .iter()
            .any(|b| !b.is_some_and(|b| b <= isize::MAX as usize))
        {
            return Err(too_large);
        }
        Ok(StreamSizes {
            dim,
            capacity,
            coordinates,
            slots,
            quaternions,
        })
    }

    /// Whether the stream carries orientations.
    pub fn oriented(&self) -> bool {
        self.quaternions > 0
    }
}

/// A stream's storage: two windows of `capacity` way points of `dim`
/// coordinates, each buffer holding both (window 0 its first half, window 1
/// its second), in memory owned as `M` says. Its lengths are checked once,
/// when it is made.
///
/// ```
/// use jerkplan::storage::{ArrayBuffers, StreamStorage};
/// use jerkplan::stream::StreamBuffers;
/// let mut b = ArrayBuffers::<3, 16>::new();
/// assert_eq!((b.dim(), b.capacity(), b.oriented()), (3, 16, false));
/// assert_eq!(b.windows()[1].points.len(), 48);
/// ```
pub struct StreamStorage<M: Memory> {
    sizes: StreamSizes,
    points: M::Points,
    tightness: M::PerWaypoint,
    speeds: M::PerWaypoint,
    plans: M::Plans,
    quaternions: M::Quaternions,
    rotations: M::Rotations,
}

/// Fixed-capacity storage: `N` way points of dimension `D` per window, no
/// heap.
pub type ArrayBuffers<const D: usize, const N: usize> = StreamStorage<Arrays<D, N>>;

/// Fixed-capacity storage with orientations.
pub type OrientedArrayBuffers<const D: usize, const N: usize> = StreamStorage<OrientedArrays<D, N>>;

/// Storage on the heap, sized at run time (feature `alloc`).
#[cfg(feature = "alloc")]
pub type HeapBuffers = StreamStorage<Heap>;

// Clone where the memory is (arrays, the heap): a copied stream resumes
// exactly where the original is (the Python binding's `copy.copy`).
impl<M: Memory> Clone for StreamStorage<M>
where
    M::Points: Clone,
    M::PerWaypoint: Clone,
    M::Plans: Clone,
    M::Quaternions: Clone,
    M::Rotations: Clone,
{
    fn clone(&self) -> Self {
        StreamStorage {
            sizes: self.sizes,
            points: self.points.clone(),
            tightness: self.tightness.clone(),
            speeds: self.speeds.clone(),
            plans: self.plans.clone(),
            quaternions: self.quaternions.clone(),
            rotations: self.rotations.clone(),
        }
    }
}

impl<M: Memory> core::fmt::Debug for StreamStorage<M> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        // The numbers are the planner's business; the layout is what a
        // reader of a `Stream`'s debug output needs.
        f.debug_struct("StreamStorage")
            .field("sizes", &self.sizes)
            .finish_non_exhaustive()
    }
}

impl<M: Memory> StreamStorage<M> {
    /// Storage from buffers the caller made: `dim` and `capacity` checked by
    /// [`StreamSizes::new`], then every length against them
    /// ([`Error::WrongLength`] naming [`Field::Storage`] otherwise). With
    /// empty `quaternions` and `rotations` the stream has no orientations.
    #[allow(clippy::too_many_arguments)]
    pub fn from_parts(
        dim: usize,
        capacity: usize,
        points: M::Points,
        tightness: M::PerWaypoint,
        speeds: M::PerWaypoint,
        plans: M::Plans,
        quaternions: M::Quaternions,
        rotations: M::Rotations,
    ) -> Result<Self, Error> {
        let oriented = !rotations.slots().is_empty() || !quaternions.slots().is_empty();
        let sizes = StreamSizes::new(dim, capacity, oriented)?;
        let rotation_slots = if oriented { sizes.slots } else { 0 };
        for (expected, actual) in [
            (sizes.coordinates, points.slots().len()),
            (sizes.slots, tightness.slots().len()),
            (sizes.slots, speeds.slots().len()),
            (sizes.slots, plans.slots().len()),
            (sizes.quaternions, quaternions.slots().len()),
            (rotation_slots, rotations.slots().len()),
        ] {
            if expected != actual {
                return Err(Error::WrongLength {
                    field: Field::Storage,
                    expected,
                    actual,
                });
            }
        }
        Ok(StreamStorage {
            sizes,
            points,
            tightness,
            speeds,
            plans,
            quaternions,
            rotations,
        })
    }

    /// The validated lengths.
    pub fn sizes(&self) -> StreamSizes {
        M::FIXED.unwrap_or(self.sizes)
    }

    /// Whether there is orientation storage.
    pub fn oriented(&self) -> bool {
        self.sizes().oriented()
    }
}

impl<const D: usize, const N: usize> StreamStorage<Arrays<D, N>> {
    /// Zeroed storage (speeds infinite: no request). `D` and `N` are checked
    /// when a stream is made from it ([`Stream::new`]).
    ///
    /// [`Stream::new`]: crate::stream::Stream::new
    pub fn new() -> Self {
        StreamStorage {
            sizes: fixed_sizes(D, N, 0),
            points: [[[0.0; D]; N]; 2],
            tightness: [[0.0; N]; 2],
            speeds: [[f64::INFINITY; N]; 2],
            plans: [[WaypointPlan::default(); N]; 2],
            quaternions: [],
            rotations: [],
        }
    }
}

impl<const D: usize, const N: usize> Default for StreamStorage<Arrays<D, N>> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const D: usize, const N: usize> StreamStorage<OrientedArrays<D, N>> {
    /// Zeroed storage with orientations.
    pub fn new() -> Self {
        StreamStorage {
            sizes: fixed_sizes(D, N, 8 * N),
            points: [[[0.0; D]; N]; 2],
            tightness: [[0.0; N]; 2],
            speeds: [[f64::INFINITY; N]; 2],
            plans: [[WaypointPlan::default(); N]; 2],
            quaternions: [[[0.0; 4]; N]; 2],
            rotations: [[RotationPlan::default(); N]; 2],
        }
    }
}

impl<const D: usize, const N: usize> Default for StreamStorage<OrientedArrays<D, N>> {
    fn default() -> Self {
        Self::new()
    }
}

/// The sizes of fixed arrays, which exist (so their lengths fit); whether
/// `D` and `N` suit a stream is checked by [`StreamSizes::new`] when one is
/// made.
const fn fixed_sizes(dim: usize, capacity: usize, quaternions: usize) -> StreamSizes {
    StreamSizes {
        dim,
        capacity,
        coordinates: 2 * capacity * dim,
        slots: 2 * capacity,
        quaternions,
    }
}

#[cfg(feature = "alloc")]
impl StreamStorage<Heap> {
    /// Zeroed storage for `capacity` way points of `dim` coordinates per
    /// window, allocated once (with `oriented`, also a quaternion and a
    /// rotation slot per way point). An allocation that fails is
    /// [`Error::StorageTooLarge`], never an abort.
    ///
    /// ```
    /// use jerkplan::storage::HeapBuffers;
    /// use jerkplan::stream::StreamBuffers;
    /// let mut b = HeapBuffers::new(3, 5, true).unwrap();
    /// let ([w0, _], o) = b.windows_oriented();
    /// assert_eq!((w0.points.len(), o.unwrap()[1].quaternions.len()), (15, 20));
    /// ```
    pub fn new(dim: usize, capacity: usize, oriented: bool) -> Result<Self, Error> {
        let sizes = StreamSizes::new(dim, capacity, oriented)?;
        let too_large = Error::StorageTooLarge { capacity, dim };
        let rotation_slots = if oriented { sizes.slots } else { 0 };
        Ok(StreamStorage {
            sizes,
            points: filled(sizes.coordinates, 0.0).ok_or(too_large)?,
            tightness: filled(sizes.slots, 0.0).ok_or(too_large)?,
            speeds: filled(sizes.slots, f64::INFINITY).ok_or(too_large)?,
            plans: filled(sizes.slots, WaypointPlan::default()).ok_or(too_large)?,
            quaternions: filled(sizes.quaternions, 0.0).ok_or(too_large)?,
            rotations: filled(rotation_slots, RotationPlan::default()).ok_or(too_large)?,
        })
    }
}

/// `n` copies of `x` in a boxed slice; `None` if the allocator refuses.
#[cfg(feature = "alloc")]
fn filled<T: Clone>(n: usize, x: T) -> Option<alloc::boxed::Box<[T]>> {
    let mut v = alloc::vec::Vec::new();
    v.try_reserve_exact(n).ok()?;
    v.resize(n, x);
    Some(v.into_boxed_slice())
}

impl<M: Memory> StreamBuffers for StreamStorage<M> {
    fn dim(&self) -> usize {
        self.sizes().dim
    }

    fn capacity(&self) -> usize {
        self.sizes().capacity
    }

    fn oriented(&self) -> bool {
        self.sizes().oriented()
    }

    fn plans(&self) -> [&[WaypointPlan]; 2] {
        let plans = self.plans.slots();
        let (p0, p1) = plans.split_at(plans.len() / 2);
        [p0, p1]
    }

    fn windows(&mut self) -> [Window<'_>; 2] {
        split_windows(
            self.points.slots_mut(),
            self.tightness.slots_mut(),
            self.speeds.slots_mut(),
            self.plans.slots_mut(),
        )
    }

    fn windows_oriented(&mut self) -> ([Window<'_>; 2], Option<[OrientationWindow<'_>; 2]>) {
        let orientation = self.sizes().oriented().then(|| {
            split_orientation_windows(self.quaternions.slots_mut(), self.rotations.slots_mut())
        });
        let windows = split_windows(
            self.points.slots_mut(),
            self.tightness.slots_mut(),
            self.speeds.slots_mut(),
            self.plans.slots_mut(),
        );
        (windows, orientation)
    }
}

/// Two windows from flat storage: each slice's first half is window 0, its
/// second half window 1.
fn split_windows<'a>(
    points: &'a mut [f64],
    tightness: &'a mut [f64],
    speeds: &'a mut [f64],
    plans: &'a mut [WaypointPlan],
) -> [Window<'a>; 2] {
    let (p0, p1) = points.split_at_mut(points.len() / 2);
    let (t0, t1) = tightness.split_at_mut(tightness.len() / 2);
    let (s0, s1) = speeds.split_at_mut(speeds.len() / 2);
    let (w0, w1) = plans.split_at_mut(plans.len() / 2);
    [
        Window {
            points: p0,
            tightness: t0,
            speeds: s0,
            plans: w0,
        },
        Window {
            points: p1,
            tightness: t1,
            speeds: s1,
            plans: w1,
        },
    ]
}

/// Two orientation windows from flat storage (halves, as [`split_windows`]).
fn split_orientation_windows<'a>(
    quaternions: &'a mut [f64],
    rotations: &'a mut [RotationPlan],
) -> [OrientationWindow<'a>; 2] {
    let (q0, q1) = quaternions.split_at_mut(quaternions.len() / 2);
    let (r0, r1) = rotations.split_at_mut(rotations.len() / 2);
    [
        OrientationWindow {
            quaternions: q0,
            rotations: r0,
        },
        OrientationWindow {
            quaternions: q1,
            rotations: r1,
        },
    ]
}

/// A planned path that owns its storage (feature `alloc`): a copy of the way
/// points, the planner's slots and, with orientations, the rotation slots,
/// allocated once. [`PlannedPath::path`] is the view every query goes
/// through.
///
/// ```
/// use jerkplan::path::{PathLimits, PathOptions};
/// use jerkplan::storage::PlannedPath;
/// use jerkplan::{Limits, Shape};
/// let lim = PathLimits::Norm(Limits::new(1.0, 5.0, 50.0).unwrap());
/// let opts = PathOptions { tightness: 0.1, ..PathOptions::default() };
/// let planned = PlannedPath::plan(&[0.0, 0.0, 1.0, 0.0, 1.0, 1.0], 2, &lim, &opts, None).unwrap();
/// let path = planned.path();
/// assert_eq!(path.len(), 3);
/// assert!(path.duration() > 2.0);
/// ```
#[cfg(feature = "alloc")]
#[derive(Clone, Debug)]
pub struct PlannedPath {
    points: alloc::boxed::Box<[f64]>,
    dim: usize,
    plans: alloc::boxed::Box<[WaypointPlan]>,
    rotations: Option<alloc::boxed::Box<[RotationPlan]>>,
}

#[cfg(feature = "alloc")]
impl PlannedPath {
    /// Plans a path through `points` (`dim` coordinates per way point, as
    /// [`crate::path::plan_path`]) into storage of its own; with
    /// `orientations`, as [`crate::path::plan_path_oriented`]. An allocation
    /// that fails is [`Error::StorageTooLarge`].
    pub fn plan(
        points: &[f64],
        dim: usize,
        limits: &crate::path::PathLimits<'_>,
        options: &crate::path::PathOptions<'_>,
        orientations: Option<&crate::orientation::Orientations<'_>>,
    ) -> Result<Self, Error> {
        // A dimension of 0 plans nothing: the planner names the error.
        let n = points.len() / dim.max(1);
        let too_large = Error::StorageTooLarge { capacity: n, dim };
        let mut plans = filled(n, WaypointPlan::default()).ok_or(too_large)?;
        let mut rotations = match orientations {
            Some(_) => Some(filled(n, RotationPlan::default()).ok_or(too_large)?),
            None => None,
        };
        match (orientations, rotations.as_deref_mut()) {
            (Some(o), Some(r)) => {
                crate::path::plan_path_oriented(points, dim, limits, options, o, &mut plans, r)?;
            }
            _ => {
                crate::path::plan_path(points, dim, limits, options, &mut plans)?;
            }
        }
        let mut copy = alloc::vec::Vec::new();
        copy.try_reserve_exact(points.len())
            .map_err(|_| too_large)?;
        copy.extend_from_slice(points);
        Ok(PlannedPath {
            points: copy.into_boxed_slice(),
            dim,
            plans,
            rotations,
        })
    }

    /// Takes ownership of a path a binding planned into storage of its own:
    /// `plans` as [`crate::path::plan_path`] (or `plan_path_oriented`, with
    /// `rotations`) left them, or one slot at rest as
    /// [`crate::path::Path::at_rest`] takes it (`points` then one way
    /// point). Checked as [`crate::path::Path::from_parts`] checks, so
    /// [`PlannedPath::path`] stays infallible.
    pub fn from_parts(
        points: alloc::vec::Vec<f64>,
        dim: usize,
        plans: alloc::vec::Vec<WaypointPlan>,
        rotations: Option<alloc::vec::Vec<RotationPlan>>,
    ) -> Result<Self, Error> {
        match (
            <&[WaypointPlan; 1]>::try_from(plans.as_slice()),
            rotations.as_deref(),
        ) {
            (Ok(slot), None) => crate::path::Path::at_rest(&points, slot, None).map(|_| ())?,
            (Ok(slot), Some(r)) => {
                let r = <&[RotationPlan; 1]>::try_from(r).map_err(|_| Error::WrongLength {
                    field: Field::Orientation,
                    expected: 1,
                    actual: r.len(),
                })?;
                crate::path::Path::at_rest(&points, slot, Some(r)).map(|_| ())?
            }
            (Err(_), r) => crate::path::Path::from_parts(&points, dim, &plans, r).map(|_| ())?,
        }
        Ok(PlannedPath {
            points: points.into_boxed_slice(),
            dim,
            plans: plans.into_boxed_slice(),
            rotations: rotations.map(alloc::vec::Vec::into_boxed_slice),
        })
    }

    /// The planned path.
    pub fn path(&self) -> crate::path::Path<'_> {
        crate::path::Path::from_planned(
            &self.points,
            self.dim,
            &self.plans,
            self.rotations.as_deref(),
        )
    }

    /// The way points as planned, way point after way point.
    pub fn points(&self) -> &[f64] {
        &self.points
    }

    /// The dimension of the way points.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// The planner's slot of each way point.
    pub fn plans(&self) -> &[WaypointPlan] {
        &self.plans
    }

    /// The rotation slot of each way point (`None` without orientations).
    pub fn rotations(&self) -> Option<&[RotationPlan]> {
        self.rotations.as_deref()
    }
}
