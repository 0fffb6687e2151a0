//! Resource limits of model loading: every input is bounded before it is read, parsed or
//! turned into an expression graph, so a hostile or mistaken model ends with a named
//! [`ModelError::Limit`] instead of a hang, a stack overflow or an allocation failure.
//! The values are documented in `docs/model-format.md` ("Limits").

use std::io::Read as _;
use std::path::Path;

use crate::errors::{Location, ModelError};

/// Largest JSON input file read, bytes (64 MiB); model files have their own, smaller
/// limits ([`MAX_MODEL_TOML_BYTES`], [`MAX_URDF_BYTES`]).
pub const MAX_FILE_BYTES: u64 = 64 << 20;
/// Deepest XML element nesting accepted in a URDF (a URDF is 3–4 levels deep).
pub const MAX_XML_DEPTH: usize = 128;
/// Most `<joint>` elements in a URDF.
pub const MAX_URDF_JOINTS: usize = 1000;
/// Most actuated joints (n_q).
pub const MAX_JOINTS: usize = 256;
/// Most contacts.
pub const MAX_CONTACTS: usize = 256;
/// Most unilateral contacts (`unilateral = true`): their states travel with the solvers'
/// fixed-size chart parameters (`graspc_runtime::chart::MAX_UNILATERAL`, the same value).
pub const MAX_UNILATERAL: usize = 64;
/// Most variables φ = [φ_d, φ_i] (n_d + n_i): Φ_d* is a dense n_d × n_d matrix.
pub const MAX_VARIABLES: usize = 1024;
/// Most nodes of the expression graph of E and Φ* (≈ 0.3 GB at [`MAX_VARIABLES`]).
pub const MAX_GRAPH_NODES: usize = 2_000_000;

/// Largest `model.toml` read, bytes (4 MiB). A model at every limit below (256 joints and
/// contacts, a full 256 × 256 synergy matrix of 25-character numbers ≈ 1.7 MB, 256
/// contacts of ≈ 1 kB) stays under 2.5 MB; the shipped ones are < 5 kB. The TOML reader
/// builds a tree of about 100 bytes per value, so the file's size alone would not bound
/// its memory: [`MAX_TOML_VALUES`] does.
pub const MAX_MODEL_TOML_BYTES: u64 = 4 << 20;
/// Most values in `model.toml`, counted before the TOML reader runs as the tokens that
/// introduce one (`=`, `,`, `[`, `{`): a model at every limit has ≈ 76 000 (the full
/// 256 × 256 synergy matrix ≈ 66 000, 256 contacts with every field ≈ 8 500, the joint
/// lists ≈ 1 300), so this leaves a factor 3; the TOML reader's tree then stays below
/// ≈ 40 MB (≈ 150 bytes a value, measured).
pub const MAX_TOML_VALUES: u64 = 250_000;
/// Deepest nesting of arrays and inline tables in `model.toml` (the synergy matrix, an
/// array of arrays, is the deepest a model needs: 2; a table header adds 1 or 2).
pub const MAX_TOML_DEPTH: u64 = 16;
/// Most `<link>` elements of a URDF's `<robot>`: a tree of [`MAX_URDF_JOINTS`] joints
/// has one link more.
pub const MAX_URDF_LINKS: u64 = MAX_URDF_JOINTS as u64 + 1;
/// Most `<visual>` and `<collision>` elements in a URDF (ten per link at the link limit;
/// the shipped models have at most one of each per link).
pub const MAX_URDF_VISUALS: u64 = 10_000;
/// Most XML elements (and other markup: comments, CDATA sections, processing
/// instructions, entity references) in a URDF. A link with a visual, a collision and its
/// inertia is ≈ 15 elements, a joint ≈ 6, a visual ≈ 4: ≈ 61 000 at the link, joint and
/// visual limits. The URDF reader keeps every element as a tree node of a few hundred
/// bytes (the whole file is parsed into a document tree before the URDF is read), so
/// this, not the file size, bounds its memory for files of small elements.
pub const MAX_XML_ELEMENTS: u64 = 100_000;
/// Most attributes over all elements of a URDF (two per element at
/// [`MAX_XML_ELEMENTS`]; a URDF element has at most four, `<limit>`, most one or two).
pub const MAX_XML_ATTRIBUTES: u64 = 200_000;
/// Largest URDF read, bytes (16 MiB). At the element limits above a URDF with numbers
/// of full precision is < 10 MB (the shipped ones are < 10 kB; meshes are separate
/// files). The URDF reader holds about 7 copies of the text at its peak (measured: a
/// 60 MB comment took 415 MB), so this bounds the text's part of the memory to ≈ 120 MB;
/// the markup's part is ≈ 600 bytes an element and ≈ 240 bytes an attribute (measured),
/// ≤ 110 MB at [`MAX_XML_ELEMENTS`] and [`MAX_XML_ATTRIBUTES`].
pub const MAX_URDF_BYTES: u64 = 16 << 20;

/// A limit error for `file`.
pub fn exceeded(file: &Path, limit: &'static str, found: u64, max: u64) -> ModelError {
    ModelError::Limit {
        file: file.to_path_buf(),
        location: None,
        limit,
        found,
        max,
    }
}

/// A limit error for `file` at byte offset `offset` of its text `src`.
pub fn exceeded_at(
    file: &Path,
    src: &str,
    offset: usize,
    limit: &'static str,
    found: u64,
    max: u64,
) -> ModelError {
    ModelError::Limit {
        file: file.to_path_buf(),
        location: Some(Location::of_offset(src, offset)),
        limit,
        found,
        max,
    }
}

/// Read a text file of at most `max` bytes, refusing anything that is not a regular file
/// (a FIFO would block, a device like `/dev/zero` never ends, a directory is no file)
/// before opening it.
pub fn read_bounded(file: &Path, max: u64) -> Result<String, ModelError> {
    let io = |source: std::io::Error| ModelError::Io {
        file: file.to_path_buf(),
        source,
    };
    let not_regular = |what: &str| ModelError::NotRegular {
        file: file.to_path_buf(),
        what: what.to_string(),
    };
    let meta = std::fs::metadata(file).map_err(io)?;
    if !meta.is_file() {
        return Err(not_regular(file_type_name(&meta.file_type())));
    }
    if meta.len() > max {
        return Err(exceeded(file, "file size in bytes", meta.len(), max));
    }
    let f = std::fs::File::open(file).map_err(io)?;
    // the file may have been replaced between the two looks: check the opened one
    let meta = f.metadata().map_err(io)?;
    if !meta.is_file() {
        return Err(not_regular(file_type_name(&meta.file_type())));
    }
    // sized from the file's length up front: growing by doubling would hold up to three
    // times the file for a moment
    let mut bytes = Vec::with_capacity(usize::try_from(meta.len().min(max) + 1).unwrap_or(0));
    f.take(max + 1).read_to_end(&mut bytes).map_err(io)?;
    if bytes.len() as u64 > max {
        return Err(exceeded(
            file,
            "file size in bytes",
            bytes.len() as u64,
            max,
        ));
    }
    String::from_utf8(bytes).map_err(|e| {
        io(std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            format!("not UTF-8 text (byte {})", e.utf8_error().valid_up_to()),
        ))
    })
}

fn file_type_name(t: &std::fs::FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt as _;
        if t.is_fifo() {
            return "a FIFO";
        }
        if t.is_char_device() || t.is_block_device() {
            return "a device";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    if t.is_dir() {
        "a directory"
    } else {
        "not a regular file"
    }
}

/// Check a URDF's markup against the limits above in one streaming pass (the XML
/// reader keeps no tree, so this pass needs no memory beyond the text): nesting depth
/// ([`MAX_XML_DEPTH`]; the URDF reader recurses per element), elements and attributes,
/// `<link>` and `<joint>` children of `<robot>`, `<visual>` and `<collision>` elements.
/// It stops at the first limit exceeded, naming the line; malformed XML is left to the
/// URDF reader, which names the error in its own terms, except where it stops this pass.
pub fn check_urdf_markup(file: &Path, src: &str) -> Result<(), ModelError> {
    use quick_xml::events::Event;
    let mut reader = quick_xml::Reader::from_str(src);
    // the URDF reader compares end tags itself; do not stop at what it would accept
    reader.config_mut().check_end_names = false;
    let (mut depth, mut elements, mut attributes) = (0u64, 0u64, 0u64);
    let (mut links, mut joints, mut visuals) = (0u64, 0u64, 0u64);
    loop {
        let at = reader.buffer_position() as usize;
        let over = |limit: &'static str, found: u64, max: u64| {
            Err(exceeded_at(file, src, at, limit, found, max))
        };
        let event = match reader.read_event() {
            Ok(Event::Eof) => return Ok(()),
            Ok(e) => e,
            Err(e) => {
                return Err(ModelError::Urdf {
                    file: file.to_path_buf(),
                    message: format!(
                        "not well-formed XML ({}): {e}",
                        Location::of_offset(src, reader.error_position() as usize)
                    ),
                });
            }
        };
        if !matches!(event, Event::Text(_) | Event::End(_)) {
            elements += 1;
            if elements > MAX_XML_ELEMENTS {
                return over("number of XML elements", elements, MAX_XML_ELEMENTS);
            }
        }
        match event {
            Event::Start(ref e) | Event::Empty(ref e) => {
                attributes += e.attributes().count() as u64;
                if attributes > MAX_XML_ATTRIBUTES {
                    return over("number of XML attributes", attributes, MAX_XML_ATTRIBUTES);
                }
                match (depth, e.local_name().as_ref()) {
                    (1, b"link") => {
                        links += 1;
                        if links > MAX_URDF_LINKS {
                            return over("number of <link> elements", links, MAX_URDF_LINKS);
                        }
                    }
                    (1, b"joint") => {
                        joints += 1;
                        if joints > MAX_URDF_JOINTS as u64 {
                            return over(
                                "number of <joint> elements",
                                joints,
                                MAX_URDF_JOINTS as u64,
                            );
                        }
                    }
                    (_, b"visual" | b"collision") => {
                        visuals += 1;
                        if visuals > MAX_URDF_VISUALS {
                            return over(
                                "number of <visual> and <collision> elements",
                                visuals,
                                MAX_URDF_VISUALS,
                            );
                        }
                    }
                    _ => {}
                }
                if matches!(event, Event::Start(_)) {
                    depth += 1;
                    if depth > MAX_XML_DEPTH as u64 {
                        return over("XML nesting depth", depth, MAX_XML_DEPTH as u64);
                    }
                }
            }
            Event::End(_) => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
}

/// Check `model.toml`'s text against [`MAX_TOML_VALUES`] and [`MAX_TOML_DEPTH`] with the
/// TOML lexer (a token stream: no values are built), before the TOML reader runs.
pub fn check_toml_size(file: &Path, src: &str) -> Result<(), ModelError> {
    use toml_parser::lexer::TokenKind as T;
    let (mut values, mut depth) = (0u64, 0u64);
    for token in toml_parser::Source::new(src).lex() {
        let at = token.span().start();
        match token.kind() {
            T::Equals | T::Comma => values += 1,
            T::LeftSquareBracket | T::LeftCurlyBracket => {
                values += 1;
                depth += 1;
                if depth > MAX_TOML_DEPTH {
                    return Err(exceeded_at(
                        file,
                        src,
                        at,
                        "nesting depth of TOML arrays and tables",
                        depth,
                        MAX_TOML_DEPTH,
                    ));
                }
            }
            T::RightSquareBracket | T::RightCurlyBracket => depth = depth.saturating_sub(1),
            _ => {}
        }
        if values > MAX_TOML_VALUES {
            return Err(exceeded_at(
                file,
                src,
                at,
                "number of TOML values",
                values,
                MAX_TOML_VALUES,
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn limit_of(e: ModelError) -> (&'static str, u64, usize) {
        match e {
            ModelError::Limit {
                limit,
                found,
                location,
                ..
            } => (limit, found, location.map_or(0, |l| l.line)),
            other => panic!("not a limit error: {other}"),
        }
    }

    #[test]
    fn urdf_markup_counts_elements_only() {
        let f = Path::new("x.urdf");
        let s = r#"<?xml version="1.0"?><!-- <a><b> --><robot name="x>y"><link name="a"/><joint name="j"><origin/></joint></robot>"#;
        assert!(check_urdf_markup(f, s).is_ok());
        let deep = "<a>".repeat(200) + &"</a>".repeat(200);
        assert_eq!(
            limit_of(check_urdf_markup(f, &deep).unwrap_err()),
            ("XML nesting depth", MAX_XML_DEPTH as u64 + 1, 1)
        );
        let ok = "<a>".repeat(MAX_XML_DEPTH) + &"</a>".repeat(MAX_XML_DEPTH);
        assert!(check_urdf_markup(f, &ok).is_ok());
    }

    #[test]
    fn urdf_markup_limits_name_the_line() {
        let f = Path::new("x.urdf");
        let links = format!("<robot>\n{}</robot>", "<link name=\"l\"/>\n".repeat(1002));
        assert_eq!(
            limit_of(check_urdf_markup(f, &links).unwrap_err()),
            ("number of <link> elements", MAX_URDF_LINKS + 1, 1003)
        );
        // <joint> inside a <transmission> is not a robot joint
        let tr = format!(
            "<robot><transmission>{}</transmission></robot>",
            "<joint name=\"j\"/>".repeat(1500)
        );
        assert!(check_urdf_markup(f, &tr).is_ok());
        let empty = format!("<robot>{}</robot>", "<a/>".repeat(100_000));
        assert_eq!(
            limit_of(check_urdf_markup(f, &empty).unwrap_err()).0,
            "number of XML elements"
        );
        let vis = format!(
            "<robot><link name=\"l\">{}</link></robot>",
            "<visual/>".repeat(10_001)
        );
        assert_eq!(
            limit_of(check_urdf_markup(f, &vis).unwrap_err()).0,
            "number of <visual> and <collision> elements"
        );
        let attrs = format!("<robot>{}</robot>", "<a b='' c='' d=''/>".repeat(90_000));
        assert_eq!(
            limit_of(check_urdf_markup(f, &attrs).unwrap_err()).0,
            "number of XML attributes"
        );
        assert!(matches!(
            check_urdf_markup(f, "<robot><link></robot"),
            Err(ModelError::Urdf { .. })
        ));
    }

    #[test]
    fn toml_size_counts_values_and_depth() {
        let f = Path::new("model.toml");
        let ok = "kind = \"planar\"\n[hand]\nq0 = [0.0, 1.5, -2e-3]\n[synergy]\nmatrix = [[1, 0], [0, 1]]\n# a, b, [c]\ns = \"[,,,]\"\n";
        assert!(check_toml_size(f, ok).is_ok());
        let many = format!("[hand]\nq0 = [{}]\n", "0,".repeat(300_000));
        assert_eq!(
            limit_of(check_toml_size(f, &many).unwrap_err()),
            ("number of TOML values", MAX_TOML_VALUES + 1, 2)
        );
        let deep = format!("x = {}", "[".repeat(100));
        assert_eq!(
            limit_of(check_toml_size(f, &deep).unwrap_err()).0,
            "nesting depth of TOML arrays and tables"
        );
    }
}
