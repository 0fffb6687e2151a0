//! The one part of an SRDF (MoveIt's Semantic Robot Description Format) graspc reads:
//! its `<disable_collisions link1="…" link2="…"/>` pairs, the link pairs the hand's
//! author says never need a collision check. Read within the URDF's limits (size, and a
//! streaming pass that keeps no tree).

use std::path::Path;

use crate::errors::{Location, ModelError};

/// The `<disable_collisions>` pairs of the SRDF `file`, in file order: (link1, link2).
/// Every other element is ignored; a pair without both links is an error naming its line.
pub fn disabled_collisions(file: &Path) -> Result<Vec<(String, String)>, ModelError> {
    use quick_xml::events::Event;
    let src = crate::limits::read_bounded(file, crate::limits::MAX_URDF_BYTES)?;
    crate::limits::check_urdf_markup(file, &src)?;
    let mut reader = quick_xml::Reader::from_str(&src);
    let mut pairs = Vec::new();
    let bad = |at: usize, message: String| ModelError::Urdf {
        file: file.to_path_buf(),
        message: format!("{} ({})", message, Location::of_offset(&src, at)),
    };
    loop {
        let at = reader.buffer_position() as usize;
        match reader.read_event() {
            Ok(Event::Eof) => return Ok(pairs),
            Ok(Event::Start(e) | Event::Empty(e))
                if e.local_name().as_ref() == b"disable_collisions" =>
            {
                let mut l1 = None;
                let mut l2 = None;
                for a in e.attributes() {
                    let a = a.map_err(|err| bad(at, format!("a malformed attribute: {err}")))?;
                    let v = a
                        .unescape_value()
                        .map_err(|err| bad(at, format!("a malformed attribute value: {err}")))?
                        .to_string();
                    match a.key.local_name().as_ref() {
                        b"link1" => l1 = Some(v),
                        b"link2" => l2 = Some(v),
                        _ => {}
                    }
                }
                match (l1, l2) {
                    (Some(a), Some(b)) => pairs.push((a, b)),
                    _ => {
                        return Err(bad(
                            at,
                            "`<disable_collisions>` needs both `link1` and `link2`".into(),
                        ));
                    }
                }
            }
            Ok(_) => {}
            Err(e) => {
                return Err(bad(
                    reader.error_position() as usize,
                    format!("not well-formed XML: {e}"),
                ));
            }
        }
    }
}
