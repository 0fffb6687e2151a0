//! Bad model input gives a named error with the file and the field (issues: generator,
//! bad input): one test per case, each checking the error's kind and its message.

use std::path::{Path, PathBuf};

use graspc_codegen::ModelError;
use graspc_codegen::model::load;

fn shipped(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../models")
        .join(name)
}

/// Copy a shipped model into a fresh directory, applying text edits to its files.
fn variant(
    name: &str,
    case: &str,
    toml_edit: &dyn Fn(String) -> String,
    urdf_edit: &dyn Fn(String) -> String,
) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("validation")
        .join(case)
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    let src = shipped(name);
    for entry in std::fs::read_dir(&src).expect("model dir") {
        let p = entry.expect("entry").path();
        let text = std::fs::read_to_string(&p).expect("model file");
        let text = if p.extension().is_some_and(|e| e == "toml") {
            toml_edit(text)
        } else {
            urdf_edit(text)
        };
        std::fs::write(dir.join(p.file_name().expect("file name")), text).expect("write");
    }
    dir
}

fn err_toml(case: &str, edit: &dyn Fn(String) -> String) -> ModelError {
    let dir = variant("rrr2d", case, edit, &|s| s);
    load(&dir).expect_err("the edited model must be rejected")
}

fn err_urdf(case: &str, edit: &dyn Fn(String) -> String) -> ModelError {
    let dir = variant("rrr2d", case, &|s| s, edit);
    load(&dir).expect_err("the edited model must be rejected")
}

fn assert_mentions(e: &ModelError, parts: &[&str]) {
    let msg = e.to_string();
    for p in parts {
        assert!(msg.contains(p), "message `{msg}` does not mention `{p}`");
    }
}

#[test]
fn shipped_models_load() {
    for m in ["rrr2d", "pinch3d"] {
        load(&shipped(m)).unwrap_or_else(|e| panic!("{m}: {e}"));
    }
}

#[test]
fn missing_model_file() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("validation/no-such-model");
    let e = load(&dir).expect_err("no model.toml");
    assert!(matches!(e, ModelError::Io { .. }), "{e:?}");
    assert_mentions(&e, &["model.toml"]);
}

#[test]
fn missing_urdf_file() {
    let e = err_toml("missing-urdf", &|s| {
        s.replace("urdf = \"rrr2d.urdf\"", "urdf = \"nope.urdf\"")
    });
    assert!(matches!(e, ModelError::Io { .. }), "{e:?}");
    assert_mentions(&e, &["nope.urdf"]);
}

#[test]
fn toml_syntax_error_has_a_line() {
    let e = err_toml("syntax", &|s| {
        s.replace("kq_min = 200.0", "kq_min = = 200.0")
    });
    let ModelError::Toml {
        location: Some(l), ..
    } = &e
    else {
        panic!("{e:?}")
    };
    assert!(l.line > 1);
    assert_mentions(&e, &["model.toml", "line"]);
}

#[test]
fn missing_field_is_named() {
    let e = err_toml("missing-field", &|s| s.replace("kind = \"planar\"\n", ""));
    assert!(matches!(e, ModelError::Toml { .. }), "{e:?}");
    assert_mentions(&e, &["model.toml", "kind"]);
}

#[test]
fn unknown_field_is_named() {
    let e = err_toml("unknown-field", &|s| {
        s.replace("kq_max = 400.0", "kq_max = 400.0\nkq_maks = 3.0")
    });
    assert_mentions(&e, &["model.toml", "kq_maks"]);
}

#[test]
fn unknown_contact_link() {
    let e = err_toml("unknown-link", &|s| {
        s.replace("link = \"f2_l3\"", "link = \"f2_l9\"")
    });
    let ModelError::UnknownLink { name, field, .. } = &e else {
        panic!("{e:?}")
    };
    assert_eq!(name, "f2_l9");
    assert_eq!(field, "contact[1].link");
    assert_mentions(&e, &["model.toml", "f2_l9", "contact[1].link", "line"]);
}

#[test]
fn unknown_joint() {
    let e = err_toml("unknown-joint", &|s| s.replace("\"f2_j3\"]", "\"f2_j7\"]"));
    let ModelError::UnknownJoint { name, field, .. } = &e else {
        panic!("{e:?}")
    };
    assert_eq!(name, "f2_j7");
    assert_eq!(field, "hand.joints[5]");
}

#[test]
fn duplicate_joint_in_the_list() {
    let e = err_toml("dup-joint", &|s| s.replace("\"f2_j3\"]", "\"f2_j2\"]"));
    assert!(
        matches!(e, ModelError::Duplicate { what: "joint", .. }),
        "{e:?}"
    );
    assert_mentions(&e, &["hand.joints[5]", "f2_j2"]);
}

#[test]
fn duplicate_link_in_the_urdf() {
    let e = err_urdf("dup-link", &|s| {
        s.replace(
            "<link name=\"f2_l3\"/>",
            "<link name=\"f2_l3\"/><link name=\"f2_l3\"/>",
        )
    });
    assert!(
        matches!(e, ModelError::Duplicate { what: "link", .. }),
        "{e:?}"
    );
    assert_mentions(&e, &["rrr2d.urdf", "f2_l3"]);
}

#[test]
fn duplicate_joint_in_the_urdf() {
    let e = err_urdf("dup-urdf-joint", &|s| {
        s.replace("<joint name=\"f2_j3\"", "<joint name=\"f2_j2\"")
    });
    assert!(
        matches!(e, ModelError::Duplicate { what: "joint", .. }),
        "{e:?}"
    );
    assert_mentions(&e, &["rrr2d.urdf", "f2_j2"]);
}

#[test]
fn chain_that_does_not_reach_the_contact_link() {
    let dir = variant(
        "rrr2d",
        "chain",
        &|s| {
            s.replace(
                "urdf_length_unit = \"m\"",
                "urdf_length_unit = \"m\"\nroot_link = \"palm\"",
            )
            .replace("link = \"f2_l3\"", "link = \"orphan\"")
        },
        &|s| {
            s.replace(
                "<link name=\"palm\"/>",
                "<link name=\"palm\"/><link name=\"orphan\"/>",
            )
        },
    );
    let e = load(&dir).expect_err("orphan link");
    assert!(matches!(e, ModelError::Chain { .. }), "{e:?}");
    assert_mentions(&e, &["orphan", "palm"]);
}

#[test]
fn mimic_of_an_unknown_joint() {
    let e = err_urdf("mimic", &|s| {
        s.replace(
            "<parent link=\"f2_l2\"/><child link=\"f2_l3\"/>",
            "<parent link=\"f2_l2\"/><child link=\"f2_l3\"/><mimic joint=\"ghost\"/>",
        )
    });
    let ModelError::UnknownJoint { name, .. } = &e else {
        panic!("{e:?}")
    };
    assert_eq!(name, "ghost");
    assert_mentions(&e, &["rrr2d.urdf", "ghost", "mimic"]);
}

#[test]
fn synergy_matrix_with_the_wrong_number_of_rows() {
    let e = err_toml("s-rows", &|s| s.replace("  [0.0, 0.0, -1.0],\n", ""));
    let ModelError::Dimension {
        expected,
        found,
        field,
        ..
    } = &e
    else {
        panic!("{e:?}")
    };
    assert_eq!((*expected, *found), (6, 5));
    assert_eq!(field, "synergy.matrix");
    assert_mentions(&e, &["model.toml", "synergy.matrix", "line"]);
}

#[test]
fn synergy_matrix_with_the_wrong_number_of_columns() {
    let e = err_toml("s-cols", &|s| {
        s.replace("  [0.0, 0.0, -1.0],\n", "  [0.0, -1.0],\n")
    });
    assert!(matches!(e, ModelError::Dimension { .. }), "{e:?}");
    assert_mentions(&e, &["synergy.matrix[5]"]);
}

#[test]
fn rank_deficient_synergy_matrix() {
    let e = err_toml("s-rank", &|s| {
        s.replace("[0.0, 0.0, 1.0],", "[1.0, 0.0, 0.0],")
            .replace("[0.0, 0.0, -1.0],", "[-1.0, 0.0, 0.0],")
    });
    let ModelError::RankDeficient { rank, expected, .. } = &e else {
        panic!("{e:?}")
    };
    assert_eq!((*rank, *expected), (2, 3));
    assert_mentions(&e, &["synergy.matrix", "rank 2"]);
}

#[test]
fn non_positive_joint_stiffness() {
    let e = err_toml("kq-neg", &|s| {
        s.replace(
            "kq = 300.0",
            "kq = [300.0, 300.0, -5.0, 300.0, 300.0, 300.0]",
        )
    });
    let ModelError::NonPositive { field, value, .. } = &e else {
        panic!("{e:?}")
    };
    assert_eq!(field, "stiffness.kq[2]");
    assert_eq!(*value, -5.0);
    assert_mentions(&e, &["model.toml", "stiffness.kq[2]", "-5"]);
}

#[test]
fn non_finite_contact_stiffness() {
    let e = err_toml("kc-nan", &|s| {
        s.replacen("stiffness = 10.0", "stiffness = nan", 1)
    });
    assert!(matches!(e, ModelError::NonPositive { .. }), "{e:?}");
    assert_mentions(&e, &["contact[0].stiffness[0]", "NaN"]);
}

#[test]
fn inverted_bounds() {
    let e = err_toml("bounds", &|s| s.replace("kq_min = 200.0", "kq_min = 500.0"));
    assert!(matches!(e, ModelError::Bounds { .. }), "{e:?}");
    assert_mentions(&e, &["stiffness.kq_min[0]", "500", "400"]);
}

#[test]
fn non_finite_bound() {
    let e = err_toml("bound-inf", &|s| {
        s.replace("kq_max = 400.0", "kq_max = inf")
    });
    assert!(matches!(e, ModelError::NonPositive { .. }), "{e:?}");
    assert_mentions(&e, &["stiffness.kq_max[0]", "inf"]);
}

#[test]
fn initial_stiffness_outside_its_bounds() {
    let e = err_toml("kq-out", &|s| s.replace("kq = 300.0", "kq = 450.0"));
    let ModelError::Bounds { field, .. } = &e else {
        panic!("{e:?}")
    };
    assert_eq!(field, "stiffness.kq[0]");
    assert_mentions(&e, &["450", "[200, 400]"]);
}

#[test]
fn two_contacts_on_the_same_frame() {
    let e = err_toml("same-frame", &|s| {
        s.replace("link = \"f2_l3\"", "link = \"f1_l3\"").replace(
            "rpy = [0.0, 0.0, 3.141592653589793]",
            "rpy = [0.0, 0.0, 0.0]",
        )
    });
    assert!(matches!(e, ModelError::InvalidField { .. }), "{e:?}");
    assert_mentions(&e, &["contact[1]", "same frame", "f1_l3"]);
}

#[test]
fn duplicate_contact_name() {
    let e = err_toml("dup-contact", &|s| {
        s.replace("name = \"tip2\"", "name = \"tip1\"")
    });
    assert!(
        matches!(
            e,
            ModelError::Duplicate {
                what: "contact",
                ..
            }
        ),
        "{e:?}"
    );
    assert_mentions(&e, &["contact[1].name", "tip1"]);
}

#[test]
fn planar_model_with_an_out_of_plane_joint() {
    let e = err_urdf("out-of-plane", &|s| {
        s.replacen(
            "<origin xyz=\"0.05 0 0\" rpy=\"0 0 0\"/><axis xyz=\"0 0 1\"/>",
            "<origin xyz=\"0.05 0 0\" rpy=\"0 0 0\"/><axis xyz=\"0 1 0\"/>",
            1,
        )
    });
    let ModelError::OutOfPlane { joint, .. } = &e else {
        panic!("{e:?}")
    };
    assert_eq!(joint, "f1_j2");
    assert_mentions(&e, &["rrr2d.urdf", "f1_j2", "x-y plane"]);
}

#[test]
fn soft_contact_in_a_planar_model() {
    let e = err_toml("soft-planar", &|s| {
        s.replacen("type = \"hard\"", "type = \"soft\"", 1)
    });
    assert_mentions(&e, &["contact[0].type", "spatial"]);
}

#[test]
fn wrong_number_of_initial_joint_values() {
    let e = err_toml("q0", &|s| {
        s.replace(
            "0.0, 1.5707963267948966, 1.5707963267948966]",
            "0.0, 1.5707963267948966]",
        )
    });
    let ModelError::Dimension {
        expected, found, ..
    } = &e
    else {
        panic!("{e:?}")
    };
    assert_eq!((*expected, *found), (6, 5));
    assert_mentions(&e, &["hand.q0"]);
}

#[test]
fn object_pose_of_the_wrong_size() {
    let e = err_toml("u0", &|s| {
        s.replace(
            "u0 = [0.0, 50.0, 0.0]",
            "u0 = [0.0, 50.0, 0.0, 0.0, 0.0, 0.0]",
        )
    });
    assert_mentions(&e, &["object.u0", "expected 3"]);
}

#[test]
fn mimic_joint_listed_as_actuated() {
    let dir = variant(
        "pinch3d",
        "mimic-listed",
        &|s| s.replace("\"b_j3\"]", "\"b_j3\", \"b_j4\"]"),
        &|s| s,
    );
    let e = load(&dir).expect_err("mimic listed");
    assert_mentions(&e, &["hand.joints[6]", "b_j4", "mimic"]);
}

#[test]
fn joint_that_moves_no_contact() {
    let dir = variant(
        "rrr2d",
        "unused-joint",
        &|s| {
            s.replace("\"f2_j3\"]", "\"f2_j3\", \"spare\"]")
                .replace("1.5707963267948966]\n", "1.5707963267948966, 0.0]\n")
                .replace(
                    "  [0.0, 0.0, -1.0],\n",
                    "  [0.0, 0.0, -1.0],\n  [0.0, 0.0, 0.0],\n",
                )
        },
        &|s| {
            s.replace("</robot>", "<link name=\"spare_l\"/><joint name=\"spare\" type=\"revolute\"><parent link=\"palm\"/><child link=\"spare_l\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint></robot>")
        },
    );
    let e = load(&dir).expect_err("joint balanced by nothing");
    assert_mentions(&e, &["spare", "not on the chain of any contact"]);
}
