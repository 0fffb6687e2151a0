//! The one rule from a model's name (its directory name) to the Rust identifiers of its
//! generated code: the module (and the generated file's name) and the model type. The
//! generator, `build.rs`, `graspc codegen` and `graspc place` all derive identifiers
//! here; the model keeps its name as given (`NAME`, messages, the model argument).
//!
//! [`rust_identifier`]:
//! 1. every ASCII letter is lower-cased, ASCII digits and `_` are kept, and every other
//!    character (`-`, `.`, a space, any non-ASCII character) becomes `_`;
//! 2. a name that then starts with a digit, or is nothing but `_`, gets the prefix `m_`;
//! 3. a Rust keyword (strict, reserved, or reserved in edition 2024: `self`, `Self`,
//!    `super`, `crate`, `fn`, `type`, `async`, `gen`, …) gets the suffix `_`.
//!
//! So `dlr_hit_ii` stays `dlr_hit_ii`, `my-hand.v2` is `my_hand_v2`, `3finger`
//! `m_3finger`, `self` `self_` and `fn` `fn_`. Two names with the same identifier (`a-b`
//! and `a_b`) cannot be compiled in together; `build.rs` refuses them by name.

/// Whether `s` (letters, digits, `_`) is a Rust keyword, i.e. not usable as an
/// identifier: syn's list of strict and reserved keywords, and `gen` (reserved from
/// edition 2024, after syn's list).
fn is_keyword(s: &str) -> bool {
    s == "gen" || syn::parse_str::<syn::Ident>(s).is_err()
}

/// The Rust identifier (module name) of the model named `name` (see the module's rule).
pub fn rust_identifier(name: &str) -> String {
    let mut id: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' {
                c.to_ascii_lowercase()
            } else {
                '_'
            }
        })
        .collect();
    if id.starts_with(|c: char| c.is_ascii_digit()) || id.chars().all(|c| c == '_') {
        id.insert_str(0, "m_");
    }
    if is_keyword(&id) {
        id.push('_');
    }
    id
}

/// The name of a model's type in its generated file: its [`rust_identifier`] in upper
/// camel case (`dlr_hit_ii` → `DlrHitIi`, `my-hand.v2` → `MyHandV2`), keeping the `_`
/// that mangled a keyword (`self` → `Self_`, `fn` → `Fn_`), so the type is never a
/// keyword nor one of the prelude's names it would shadow.
pub fn type_name(name: &str) -> String {
    let id = rust_identifier(name);
    let mut ty: String = id
        .split('_')
        .map(|p| {
            let mut c = p.chars();
            c.next()
                .map(|f| f.to_ascii_uppercase().to_string() + c.as_str())
                .unwrap_or_default()
        })
        .collect();
    if id.ends_with('_') {
        ty.push('_');
    }
    ty
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_map_to_identifiers() {
        for (name, id, ty) in [
            ("dlr_hit_ii", "dlr_hit_ii", "DlrHitIi"),
            ("rrr2d", "rrr2d", "Rrr2d"),
            ("my-hand.v2", "my_hand_v2", "MyHandV2"),
            ("3finger", "m_3finger", "M3finger"),
            ("self", "self_", "Self_"),
            ("Self", "self_", "Self_"),
            ("fn", "fn_", "Fn_"),
            ("type", "type_", "Type_"),
            ("async", "async_", "Async_"),
            ("gen", "gen_", "Gen_"),
            ("crate", "crate_", "Crate_"),
            ("super", "super_", "Super_"),
            ("_", "m__", "M_"),
            ("Main Hand", "main_hand", "MainHand"),
            ("händ", "h_nd", "HNd"),
        ] {
            assert_eq!(rust_identifier(name), id, "{name}");
            assert_eq!(type_name(name), ty, "{name}");
            assert!(syn::parse_str::<syn::Ident>(id).is_ok(), "{id}");
            assert!(syn::parse_str::<syn::Ident>(ty).is_ok(), "{ty}");
        }
    }
}
