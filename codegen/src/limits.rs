//! Resource limits of model loading: every input is bounded before it is read, parsed or
//! turned into an expression graph, so a hostile or mistaken model ends with a named
//! [`ModelError::Limit`] instead of a hang, a stack overflow or an allocation failure.
//! The values are documented in `docs/model-format.md` ("Limits").

use std::io::Read as _;
use std::path::Path;

use crate::errors::ModelError;

/// Largest `model.toml` or URDF file read, bytes (64 MiB; the shipped models are < 20 kB).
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

/// A limit error for `file`.
pub fn exceeded(file: &Path, limit: &'static str, found: u64, max: u64) -> ModelError {
    ModelError::Limit {
        file: file.to_path_buf(),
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
    let mut bytes = Vec::new();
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

/// The deepest element nesting of an XML text, stopping as soon as it exceeds `max`
/// (`Err(depth)`). Comments, processing instructions, declarations, CDATA sections and
/// quoted attribute values are skipped, so no `<` inside them counts.
pub fn xml_depth(src: &str, max: usize) -> Result<usize, usize> {
    let b = src.as_bytes();
    let (mut i, mut depth, mut deepest) = (0usize, 0usize, 0usize);
    let skip_to = |from: usize, pat: &[u8]| -> usize {
        b[from..]
            .windows(pat.len())
            .position(|w| w == pat)
            .map_or(b.len(), |p| from + p + pat.len())
    };
    while i < b.len() {
        if b[i] != b'<' {
            i += 1;
            continue;
        }
        let rest = &b[i..];
        if rest.starts_with(b"<!--") {
            i = skip_to(i + 4, b"-->");
        } else if rest.starts_with(b"<![CDATA[") {
            i = skip_to(i + 9, b"]]>");
        } else if rest.starts_with(b"<?") {
            i = skip_to(i + 2, b"?>");
        } else if rest.starts_with(b"<!") {
            i = skip_to(i + 2, b">");
        } else if rest.starts_with(b"</") {
            depth = depth.saturating_sub(1);
            i = skip_to(i + 2, b">");
        } else {
            // an opening tag: find its end outside quoted attribute values
            let mut j = i + 1;
            let mut quote = 0u8;
            while j < b.len() {
                let c = b[j];
                if quote != 0 {
                    if c == quote {
                        quote = 0;
                    }
                } else if c == b'"' || c == b'\'' {
                    quote = c;
                } else if c == b'>' {
                    break;
                }
                j += 1;
            }
            let self_closing = j > i + 1 && j < b.len() && b[j - 1] == b'/';
            if !self_closing {
                depth += 1;
                deepest = deepest.max(depth);
                if depth > max {
                    return Err(depth);
                }
            }
            i = j + 1;
        }
    }
    Ok(deepest)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn xml_depth_counts_elements_only() {
        let s = r#"<?xml version="1.0"?><!-- <a><b> --><robot name="x>y"><link name="a"/><joint><origin/></joint></robot>"#;
        assert_eq!(xml_depth(s, 10), Ok(2));
        let deep = "<a>".repeat(50) + &"</a>".repeat(50);
        assert_eq!(xml_depth(&deep, 10), Err(11));
        assert_eq!(xml_depth(&deep, 50), Ok(50));
    }
}
