//! Solver stops in the outputs: one enum value per stop, never a `converged` flag stored
//! beside it nor a name compared as a string. The JSON keeps its two keys, `converged`
//! (bool) and `stop_reason` (a snake-case word), both written from the one enum.

use graspc_runtime::{InnerStop, OuterStop};
use serde::Serialize;
use serde::ser::{SerializeMap, Serializer};

/// A solver's stop reason: its snake-case name and whether it counts as converged.
pub trait StopReason: Copy {
    /// The snake-case word of the JSON's `stop_reason`.
    fn name(self) -> &'static str;
    /// Whether the solve reached its goal (the JSON's `converged`).
    fn converged(self) -> bool;
}

impl StopReason for OuterStop {
    fn name(self) -> &'static str {
        OuterStop::name(self)
    }
    fn converged(self) -> bool {
        OuterStop::converged(self)
    }
}

impl StopReason for InnerStop {
    fn name(self) -> &'static str {
        match self {
            InnerStop::Converged => "converged",
            InnerStop::IterationLimit => "iteration_limit",
            InnerStop::Stalled => "stalled",
            InnerStop::ActiveSetCycle => "active_set_cycle",
            InnerStop::Released => "object_released",
        }
    }
    fn converged(self) -> bool {
        self == InnerStop::Converged
    }
}

/// What an inner stop means for the user, to follow its name in an error message
/// (empty where the name says it all).
pub fn inner_stop_detail(stop: InnerStop) -> &'static str {
    match stop {
        InnerStop::Released => {
            ": every contact would open (the closed ones pull, the open ones do not touch), so \
             nothing holds the object at this load and these synergy references"
        }
        InnerStop::ActiveSetCycle => {
            ": the contacts' open/closed states cycle without a consistent set"
        }
        InnerStop::Converged | InnerStop::IterationLimit | InnerStop::Stalled => "",
    }
}

/// A stop as the outputs carry it: serialized (flattened into its output) as the two
/// keys `converged` and `stop_reason`; displayed as the stop's name.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Stop<S: StopReason>(pub S);

impl<S: StopReason> Stop<S> {
    /// Whether the solve reached its goal.
    pub fn converged(self) -> bool {
        self.0.converged()
    }
    /// The stop's snake-case name.
    pub fn name(self) -> &'static str {
        self.0.name()
    }
}

impl<S: StopReason> Serialize for Stop<S> {
    fn serialize<Z: Serializer>(&self, s: Z) -> Result<Z::Ok, Z::Error> {
        let mut m = s.serialize_map(Some(2))?;
        m.serialize_entry("converged", &self.0.converged())?;
        m.serialize_entry("stop_reason", self.0.name())?;
        m.end()
    }
}

impl<S: StopReason> std::fmt::Display for Stop<S> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.0.name())
    }
}

/// Serializes a stop as its name alone (for a field such as `stop_reason` without a
/// `converged` beside it): `#[serde(serialize_with = "graspc::stop::as_name")]`.
pub fn as_name<S: StopReason, Z: Serializer>(stop: &S, s: Z) -> Result<Z::Ok, Z::Error> {
    s.serialize_str(stop.name())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The two keys come from the one enum, with the names the CLI has always printed.
    #[test]
    fn stop_serializes_as_two_keys() {
        #[derive(Serialize)]
        struct Out {
            a: u8,
            #[serde(flatten)]
            stop: Stop<OuterStop>,
        }
        let v = serde_json::to_value(Out {
            a: 1,
            stop: Stop(OuterStop::StationaryOnBounds),
        })
        .expect("json");
        assert_eq!(
            v,
            serde_json::json!({"a": 1, "converged": false, "stop_reason": "stationary_on_bounds"})
        );
        let v = serde_json::to_value(Out {
            a: 1,
            stop: Stop(OuterStop::Converged),
        })
        .expect("json");
        assert_eq!(v["converged"], true);
        assert_eq!(v["stop_reason"], "converged");
        // every outer stop has a distinct name, and exactly one converges
        let names: std::collections::BTreeSet<_> =
            OuterStop::ALL.iter().map(|s| s.name()).collect();
        assert_eq!(names.len(), OuterStop::ALL.len());
        assert_eq!(OuterStop::ALL.iter().filter(|s| s.converged()).count(), 1);
        assert_eq!(
            Stop(InnerStop::ActiveSetCycle).to_string(),
            "active_set_cycle"
        );
    }
}
