//! One word per concept on every surface: each C enumerator of
//! `include/jerkplan.h` is `JP_` + a prefix + the core's `name()` in
//! capitals (`-` as `_`), with the number the binding maps that core value
//! to. Nothing is listed twice: the names come from the core (`name()`,
//! `ALL`), the constants from the committed header (which `tests/header.rs`
//! keeps equal to these sources), the numbers from the binding's own
//! mapping functions.

use std::collections::HashMap;

use jerkplan::path::PieceKind;
use jerkplan::stream::{PushOutcome, Status};
use jerkplan::{Error, Field, Shape};

use crate::error::jp_error;
use crate::path::piece_kind;
use crate::stream::{outcome, state};

/// Every `NAME = number,` enumerator of the header.
fn header_constants() -> HashMap<String, i64> {
    let header = include_str!("../include/jerkplan.h");
    header
        .lines()
        .filter_map(|line| {
            let (name, value) = line.trim().trim_end_matches(',').split_once(" = ")?;
            let ok = name.starts_with("JP_")
                && name.bytes().all(|b| b == b'_' || b.is_ascii_alphanumeric());
            Some((name.to_string(), value.parse().ok().filter(|_| ok)?))
        })
        .collect()
}

/// `JP_` + `prefix` + `name` in capitals.
fn constant(prefix: &str, name: &str) -> String {
    format!("JP_{prefix}{}", name.to_uppercase().replace('-', "_"))
}

fn check(constants: &HashMap<String, i64>, prefix: &str, name: &str, number: i64) {
    let c = constant(prefix, name);
    assert_eq!(
        constants.get(&c),
        Some(&number),
        "the core's name {name:?} should be the C constant {c} = {number}"
    );
}

#[test]
fn c_constants_are_the_core_names() {
    let h = header_constants();
    for shape in Shape::ALL {
        let number = (0..)
            .find(|k| crate::limits::shape(*k).ok() == Some(shape))
            .unwrap();
        check(&h, "SHAPE_", shape.name(), i64::from(number));
    }
    for kind in PieceKind::ALL {
        check(&h, "PIECE_", kind.name(), piece_kind(kind) as i64);
    }
    for o in PushOutcome::ALL {
        check(&h, "PUSH_", o.name(), outcome(o) as i64);
    }
    for s in Status::ALL {
        check(&h, "MOTION_", s.name(), state(s) as i64);
    }
    for s in jerkplan::motion::Sync::ALL {
        check(&h, "SYNC_", s.name(), crate::motion::sync_code(s) as i64);
    }
    for e in core_errors() {
        check(&h, "", e.name(), jp_error::from_core(&e) as i64);
        assert_eq!(jp_error::from_core(&e) as i32, e.code());
    }
}

/// Every variant of the core's error (a new one must be added here, where
/// the check above then asks for its C constant).
pub(crate) fn core_errors() -> [Error; 20] {
    let f = Field::MaxJerk;
    [
        Error::NotFinite {
            field: f,
            value: f64::NAN,
        },
        Error::NotPositive {
            field: f,
            value: 0.0,
        },
        Error::SpeedAboveLimit {
            field: f,
            value: 2.0,
            limit: 1.0,
        },
        Error::VelocityAwayFromTarget {
            field: f,
            value: 1.0,
        },
        Error::Infeasible {
            needed_distance: 1.0,
            distance: 0.5,
            reachable_end_speed: 0.1,
        },
        Error::OutOfRange,
        Error::NotFiniteAt {
            field: f,
            index: 1,
            value: f64::INFINITY,
        },
        Error::OutOfDomainAt {
            field: f,
            index: 1,
            value: -1.0,
        },
        Error::RepeatedWaypoint { index: 1 },
        Error::TooFewWaypoints { count: 1 },
        Error::WrongLength {
            field: f,
            expected: 2,
            actual: 1,
        },
        Error::WindowFull { capacity: 8 },
        Error::Stopping,
        Error::StorageTooLarge {
            capacity: usize::MAX,
            dim: 1,
        },
        Error::LimitOutOfRange {
            field: f,
            value: 1e150,
            min: 1.0,
            max: 2.0,
        },
        Error::LimitOutOfRangeAt {
            field: f,
            index: 1,
            value: 1e150,
            min: 1.0,
            max: 2.0,
        },
        Error::TooManySamples {
            period: 1e-9,
            count: 10,
            cap: 9,
        },
        Error::RepeatsPrevious,
        Error::DurationBelowMinimum {
            value: 1.0,
            minimum: 2.0,
        },
        Error::ClockHorizon {
            horizon: 8_589_934_592.0,
        },
    ]
}
