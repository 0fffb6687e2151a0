//! Where a URDF's mesh file is. A mesh is named `package://NAME/PATH`, `file:///PATH`, an
//! absolute path or a path relative to the URDF's folder, and it is read only from inside
//! the **package roots**: the URDF's folder and that folder's parent, every
//! `--package-path DIR` and every entry of `GRASPC_PACKAGE_PATH` (colon-separated, as
//! ROS's `ROS_PACKAGE_PATH`). Containment is decided after `..` and symbolic links are
//! resolved; a name that leaves the roots is an error, and nothing outside them is opened.
//!
//! `package://NAME` is, in each root in turn (package paths first, then the URDF's
//! folders): the root itself when its folder is named NAME or its `package.xml` names
//! NAME; else the sub-folder NAME; else a sub-folder whose `package.xml` names NAME (one
//! level down, as a ROS workspace's `src/` holds its packages).

use std::path::{Component, Path, PathBuf};

/// The environment variable listing more package roots, colon-separated.
pub const PACKAGE_PATH_VAR: &str = "GRASPC_PACKAGE_PATH";

/// Largest `package.xml` read while looking for a package's name, bytes.
const MAX_PACKAGE_XML_BYTES: u64 = 1 << 20;

/// The folders mesh files may be read from.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct PackageRoots {
    /// Canonical package-path folders, in search order.
    package_paths: Vec<PathBuf>,
    /// The URDF's canonical folder.
    urdf_dir: Option<PathBuf>,
    /// Every root, canonical: package paths, then the URDF's folder and its parent.
    roots: Vec<PathBuf>,
}

/// A mesh name resolved inside the roots.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Resolved {
    /// The file exists (canonical path, inside a root).
    Found(PathBuf),
    /// The name stays inside the roots but no file is there.
    Missing(PathBuf),
}

/// Why a mesh name was refused.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum ResolveError {
    /// The path leaves the package roots (after `..` and symbolic links).
    #[error("`{uri}` resolves to {}, outside the package roots ({}); add its package's folder with --package-path or {PACKAGE_PATH_VAR}", path.display(), list(roots))]
    Escapes {
        /// The name as the URDF gives it.
        uri: String,
        /// Where it leads.
        path: PathBuf,
        /// The roots.
        roots: Vec<PathBuf>,
    },
    /// No root holds the package.
    #[error(
        "`{uri}`: no package `{name}` in the package roots ({}); add the folder holding it with --package-path or {PACKAGE_PATH_VAR}",
        list(roots)
    )]
    UnknownPackage {
        /// The name as the URDF gives it.
        uri: String,
        /// The package.
        name: String,
        /// The roots searched.
        roots: Vec<PathBuf>,
    },
    /// A scheme other than `package://` and `file://`, or an empty name.
    #[error("`{uri}`: {what}")]
    Unsupported {
        /// The name as the URDF gives it.
        uri: String,
        /// What is wrong.
        what: &'static str,
    },
}

fn list(roots: &[PathBuf]) -> String {
    if roots.is_empty() {
        return "none".into();
    }
    roots
        .iter()
        .map(|r| r.display().to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

impl PackageRoots {
    /// The roots of the URDF `urdf_file`, with `package_paths` (the `--package-path`
    /// folders, in order) and the folders of [`PACKAGE_PATH_VAR`].
    pub fn new(urdf_file: &Path, package_paths: &[PathBuf]) -> Self {
        let env = std::env::var(PACKAGE_PATH_VAR).ok();
        Self::with_env(urdf_file, package_paths, env.as_deref())
    }

    /// [`PackageRoots::new`] with the variable's value given (`None`: unset).
    pub fn with_env(urdf_file: &Path, package_paths: &[PathBuf], env: Option<&str>) -> Self {
        let mut package_paths: Vec<PathBuf> = package_paths
            .iter()
            .cloned()
            .chain(
                env.unwrap_or_default()
                    .split(':')
                    .filter(|s| !s.is_empty())
                    .map(PathBuf::from),
            )
            .filter_map(|p| p.canonicalize().ok())
            .filter(|p| p.is_dir())
            .collect();
        dedup(&mut package_paths);
        let urdf_dir = urdf_file
            .parent()
            .map(|d| {
                if d.as_os_str().is_empty() {
                    Path::new(".")
                } else {
                    d
                }
            })
            .and_then(|d| d.canonicalize().ok());
        let mut roots = package_paths.clone();
        if let Some(d) = &urdf_dir {
            roots.push(d.clone());
            if let Some(p) = d.parent() {
                roots.push(p.to_path_buf());
            }
        }
        dedup(&mut roots);
        PackageRoots {
            package_paths,
            urdf_dir,
            roots,
        }
    }

    /// Every root, canonical.
    pub fn roots(&self) -> &[PathBuf] {
        &self.roots
    }

    /// Resolve a mesh name of the URDF.
    pub fn resolve(&self, uri: &str) -> Result<Resolved, ResolveError> {
        let unsupported = |what| ResolveError::Unsupported {
            uri: uri.to_string(),
            what,
        };
        let path = if let Some(rest) = uri.strip_prefix("package://") {
            let (name, rel) = rest.split_once('/').unwrap_or((rest, ""));
            if name.is_empty() || rel.is_empty() {
                return Err(unsupported("a package:// name needs a package and a path"));
            }
            let pkg = self
                .package(name)
                .ok_or_else(|| ResolveError::UnknownPackage {
                    uri: uri.to_string(),
                    name: name.to_string(),
                    roots: self.roots.clone(),
                })?;
            pkg.join(
                relative(rel)
                    .ok_or_else(|| unsupported("the path after the package must be relative"))?,
            )
        } else if let Some(rest) = uri.strip_prefix("file://") {
            let p = Path::new(rest);
            if !p.is_absolute() {
                return Err(unsupported("a file:// name must be an absolute path"));
            }
            p.to_path_buf()
        } else if uri.contains("://") {
            return Err(unsupported(
                "only package:// and file:// names, and plain paths, are supported",
            ));
        } else if uri.is_empty() {
            return Err(unsupported("the mesh has no file name"));
        } else {
            let p = Path::new(uri);
            if p.is_absolute() {
                p.to_path_buf()
            } else {
                match &self.urdf_dir {
                    Some(d) => d.join(p),
                    None => p.to_path_buf(),
                }
            }
        };
        self.contain(uri, &path)
    }

    /// `path` if it is inside a root: its canonical form when it exists (symbolic links
    /// followed), else its lexical form (`..` applied).
    pub fn contain(&self, uri: &str, path: &Path) -> Result<Resolved, ResolveError> {
        let escapes = |p: PathBuf| ResolveError::Escapes {
            uri: uri.to_string(),
            path: p,
            roots: self.roots.clone(),
        };
        let inside = |p: &Path| self.roots.iter().any(|r| p.starts_with(r));
        match path.canonicalize() {
            Ok(c) => {
                if inside(&c) {
                    Ok(Resolved::Found(c))
                } else {
                    Err(escapes(c))
                }
            }
            Err(_) => {
                let lexical = normalise(path);
                if inside(&lexical) {
                    Ok(Resolved::Missing(lexical))
                } else {
                    Err(escapes(lexical))
                }
            }
        }
    }

    /// The folder of package `name`.
    fn package(&self, name: &str) -> Option<PathBuf> {
        let urdf_roots: Vec<PathBuf> = self
            .urdf_dir
            .iter()
            .flat_map(|d| [Some(d.clone()), d.parent().map(Path::to_path_buf)])
            .flatten()
            .collect();
        for root in self.package_paths.iter().chain(&urdf_roots) {
            let named = root.file_name().and_then(|n| n.to_str()) == Some(name);
            if named || package_name(root).as_deref() == Some(name) {
                return Some(root.clone());
            }
            let sub = root.join(name);
            if sub.is_dir() {
                return Some(sub);
            }
            let Ok(entries) = std::fs::read_dir(root) else {
                continue;
            };
            let mut subs: Vec<PathBuf> = entries
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.is_dir())
                .collect();
            subs.sort();
            if let Some(s) = subs
                .into_iter()
                .find(|s| package_name(s).as_deref() == Some(name))
            {
                return Some(s);
            }
        }
        None
    }
}

/// The `<name>` of `dir/package.xml`, if it has one.
fn package_name(dir: &Path) -> Option<String> {
    let file = dir.join("package.xml");
    if file.metadata().ok()?.len() > MAX_PACKAGE_XML_BYTES {
        return None;
    }
    let text = std::fs::read_to_string(file).ok()?;
    let start = text.find("<name>")? + "<name>".len();
    let end = text[start..].find("</name>")? + start;
    Some(text[start..end].trim().to_string())
}

/// `rel` as a relative path (`None` if it is absolute).
fn relative(rel: &str) -> Option<&Path> {
    let p = Path::new(rel);
    (!p.is_absolute()).then_some(p)
}

/// `path` with `.` dropped and each `..` removing the component before it.
fn normalise(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in path.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => {
                out.pop();
            }
            other => out.push(other.as_os_str()),
        }
    }
    out
}

fn dedup(v: &mut Vec<PathBuf>) {
    let mut seen = Vec::new();
    v.retain(|p| {
        if seen.contains(p) {
            false
        } else {
            seen.push(p.clone());
            true
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A workspace: `ws/src/hand_pkg/{package.xml, urdf/hand.urdf, meshes/a.stl}`, a
    /// folder `other/` with `secret.stl` outside it.
    fn workspace() -> (PathBuf, PathBuf) {
        let base = std::env::temp_dir().join(format!(
            "graspc-resolve-{}-{}",
            std::process::id(),
            std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map_or(0, |d| d.as_nanos())
        ));
        let pkg = base.join("ws/src/hand_pkg");
        std::fs::create_dir_all(pkg.join("urdf")).unwrap();
        std::fs::create_dir_all(pkg.join("meshes")).unwrap();
        std::fs::create_dir_all(base.join("other")).unwrap();
        std::fs::write(
            pkg.join("package.xml"),
            "<package><name>my_hand</name></package>",
        )
        .unwrap();
        std::fs::write(pkg.join("urdf/hand.urdf"), "<robot name='h'/>").unwrap();
        std::fs::write(pkg.join("meshes/a.stl"), "solid a\nendsolid a\n").unwrap();
        std::fs::write(base.join("other/secret.stl"), "solid s\nendsolid s\n").unwrap();
        (base, pkg)
    }

    #[test]
    fn packages_resolve_by_folder_name_by_package_xml_and_by_package_path() {
        let (base, pkg) = workspace();
        let urdf = pkg.join("urdf/hand.urdf");
        let mesh = pkg.join("meshes/a.stl").canonicalize().unwrap();
        // the URDF's parent folder is named hand_pkg
        let r = PackageRoots::with_env(&urdf, &[], None);
        assert_eq!(
            r.resolve("package://hand_pkg/meshes/a.stl"),
            Ok(Resolved::Found(mesh.clone()))
        );
        // its package.xml names my_hand
        assert_eq!(
            r.resolve("package://my_hand/meshes/a.stl"),
            Ok(Resolved::Found(mesh.clone()))
        );
        // relative to the URDF's folder, and file:// inside the roots
        assert_eq!(
            r.resolve("../meshes/a.stl"),
            Ok(Resolved::Found(mesh.clone()))
        );
        let file = format!("file://{}", mesh.display());
        assert_eq!(r.resolve(&file), Ok(Resolved::Found(mesh.clone())));
        // a URDF elsewhere finds the package through the package path (ws/src holds it)
        let lone = base.join("other/hand.urdf");
        let r = PackageRoots::with_env(&lone, &[base.join("ws/src")], None);
        assert_eq!(
            r.resolve("package://my_hand/meshes/a.stl"),
            Ok(Resolved::Found(mesh.clone()))
        );
        let env = base.join("ws/src").display().to_string();
        let r = PackageRoots::with_env(&lone, &[], Some(&format!("/nonexistent:{env}")));
        assert_eq!(
            r.resolve("package://hand_pkg/meshes/a.stl"),
            Ok(Resolved::Found(mesh))
        );
        assert!(matches!(
            r.resolve("package://nope/meshes/a.stl"),
            Err(ResolveError::UnknownPackage { .. })
        ));
        std::fs::remove_dir_all(base).unwrap();
    }

    #[test]
    fn names_that_leave_the_roots_are_refused() {
        let (base, pkg) = workspace();
        let urdf = pkg.join("urdf/hand.urdf");
        let r = PackageRoots::with_env(&urdf, &[], None);
        let escapes = |uri: &str| matches!(r.resolve(uri), Err(ResolveError::Escapes { .. }));
        assert!(escapes("package://hand_pkg/../../../other/secret.stl"));
        assert!(escapes(
            "package://hand_pkg/../../../../../../../../etc/passwd"
        ));
        assert!(escapes("/etc/passwd"));
        assert!(escapes("file:///etc/passwd"));
        assert!(escapes(
            &base.join("other/secret.stl").display().to_string()
        ));
        // a missing file that escapes is refused too (lexically), one inside is Missing
        assert!(escapes("package://hand_pkg/../../../other/none.stl"));
        assert!(matches!(
            r.resolve("package://hand_pkg/meshes/none.stl"),
            Ok(Resolved::Missing(_))
        ));
        // a symbolic link inside the package pointing out of it
        #[cfg(unix)]
        {
            let link = pkg.join("meshes/link.stl");
            std::os::unix::fs::symlink(base.join("other/secret.stl"), &link).unwrap();
            assert!(escapes("package://hand_pkg/meshes/link.stl"));
        }
        assert!(matches!(
            r.resolve("http://example.com/a.stl"),
            Err(ResolveError::Unsupported { .. })
        ));
        std::fs::remove_dir_all(base).unwrap();
    }
}
