//! Random requests for the comparisons with Ruckig, and their count and
//! seed from the environment.
//!
//! The generator is the core crate's (`crates/jerkplan/tests/common/requests.rs`,
//! the one its property tests draw from), included here by path and
//! re-exported, so that a seed gives the same requests in both crates.
//!
//! ```
//! use jerkplan_reference::requests::{in_limit_requests, inside};
//! let rs = in_limit_requests(16, 1);
//! assert!(rs.iter().all(inside));
//! ```

#[path = "../../jerkplan/tests/common/requests.rs"]
mod generator;

pub use generator::*;

/// A whole number from the environment variable `name` (`_` separators
/// allowed, as in `JERKPLAN_RUCKIG_CASES=100_000`), or `None` if unset or
/// not a number.
///
/// ```
/// use jerkplan_reference::requests::env_u64;
/// let cases = env_u64("JERKPLAN_RUCKIG_CASES").unwrap_or(20_000);
/// # let _ = cases;
/// ```
pub fn env_u64(name: &str) -> Option<u64> {
    std::env::var(name)
        .ok()
        .and_then(|s| s.replace('_', "").parse().ok())
}

/// `JERKPLAN_RUCKIG_CASES`, or `default`: how many requests a comparison
/// draws or compares (each test says which).
///
/// ```
/// let n = jerkplan_reference::requests::cases(20_000);
/// # let _ = n;
/// ```
pub fn cases(default: u64) -> u64 {
    env_u64("JERKPLAN_RUCKIG_CASES").unwrap_or(default)
}

/// `JERKPLAN_SEED`, or the test's own `default`.
///
/// ```
/// let seed = jerkplan_reference::requests::seed(9);
/// # let _ = seed;
/// ```
pub fn seed(default: u64) -> u64 {
    env_u64("JERKPLAN_SEED").unwrap_or(default)
}

/// Whether the start is inside the limits as Ruckig's brake sees them for
/// constant jerk (`|v1| ≤ vmax`, `|a1| ≤ amax`, and the speed reached by
/// ramping `a1` to zero, `|v1 + a1·|a1|/(2 jmax)| ≤ vmax`): then Ruckig
/// plans no brake pre-trajectory and both planners solve the same problem
/// (design §8).
///
/// ```
/// use jerkplan_reference::requests::{inside, make_anystate_request, SplitMix};
/// let r = make_anystate_request(SplitMix(1).raw(), false);
/// let _same_problem = inside(&r);
/// ```
pub fn inside(r: &Request) -> bool {
    let (vm, am, jm) = (
        r.limits.max_velocity(),
        r.limits.max_acceleration(),
        r.limits.max_jerk(),
    );
    r.v1.abs() <= vm && r.a1.abs() <= am && (r.v1 + r.a1 * r.a1.abs() / (2.0 * jm)).abs() <= vm
}

/// The next any-state request from `rng` that is [`inside`] the limits and
/// that `keep` accepts (the others are drawn and dropped).
///
/// ```
/// use jerkplan_reference::requests::{draw_inside, SplitMix};
/// let mut rng = SplitMix(1);
/// let r = draw_inside(&mut rng, |r| r.p1 != r.p2);
/// assert!(r.p1 != r.p2);
/// ```
pub fn draw_inside(rng: &mut SplitMix, keep: impl Fn(&Request) -> bool) -> Request {
    loop {
        let r = make_anystate_request(rng.raw(), false);
        if inside(&r) && keep(&r) {
            return r;
        }
    }
}

/// `n` in-limit any-state requests with a distance to cover (`p1 ≠ p2`),
/// seeded with `seed`: the benches' inputs.
///
/// ```
/// let rs = jerkplan_reference::requests::in_limit_requests(256, 1);
/// assert_eq!(rs.len(), 256);
/// ```
pub fn in_limit_requests(n: usize, seed: u64) -> Vec<Request> {
    let mut rng = SplitMix(seed);
    (0..n)
        .map(|_| draw_inside(&mut rng, |r| r.p1 != r.p2))
        .collect()
}

/// Many axes' requests as columns (one `Vec` a quantity, one entry an
/// axis): the shape of both `jerkplan::motion::plan_motion`'s and Ruckig's
/// n-DoF inputs.
///
/// ```
/// use jerkplan_reference::requests::{in_limit_requests, Columns};
/// let c = Columns::of(&in_limit_requests(7, 1));
/// assert_eq!(c.p1.len(), 7);
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Columns {
    pub p1: Vec<f64>,
    pub v1: Vec<f64>,
    pub a1: Vec<f64>,
    pub p2: Vec<f64>,
    pub v2: Vec<f64>,
    pub vmax: Vec<f64>,
    pub amax: Vec<f64>,
    pub jmax: Vec<f64>,
}

impl Columns {
    /// The columns of `axes`, in their order.
    ///
    /// ```
    /// use jerkplan_reference::requests::{in_limit_requests, Columns};
    /// let axes = in_limit_requests(2, 1);
    /// assert_eq!(Columns::of(&axes).v2, [axes[0].v2, axes[1].v2]);
    /// ```
    pub fn of(axes: &[Request]) -> Self {
        let col = |f: &dyn Fn(&Request) -> f64| axes.iter().map(f).collect::<Vec<f64>>();
        Columns {
            p1: col(&|r| r.p1),
            v1: col(&|r| r.v1),
            a1: col(&|r| r.a1),
            p2: col(&|r| r.p2),
            v2: col(&|r| r.v2),
            vmax: col(&|r| r.limits.max_velocity()),
            amax: col(&|r| r.limits.max_acceleration()),
            jmax: col(&|r| r.limits.max_jerk()),
        }
    }

    /// How many axes.
    ///
    /// ```
    /// # use jerkplan_reference::requests::{in_limit_requests, Columns};
    /// assert_eq!(Columns::of(&in_limit_requests(3, 1)).axes(), 3);
    /// ```
    pub fn axes(&self) -> usize {
        self.p1.len()
    }
}
