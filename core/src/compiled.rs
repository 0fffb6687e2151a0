//! The models compiled in by `build.rs`: one module of generated code per model under
//! `models/`. Each generated file defines its model type (a zero-sized struct
//! implementing [`GraspModel`](graspc_runtime::GraspModel) with fixed sizes, no heap
//! allocation), re-exported here: `compiled::Rrr2d` is `compiled::rrr2d::Rrr2d`. The
//! index is `graspc_codegen::Builder`'s, as a user's own crate includes it.

include!(concat!(env!("OUT_DIR"), "/graspc_models.rs"));
include!(concat!(env!("OUT_DIR"), "/with_compiled_model.rs"));
