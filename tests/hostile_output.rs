//! Hostile output paths (issue 23, items 1, 5 and the output parts of 7): what graspc does
//! with each kind of thing at an output path — a character device, a FIFO, a symbolic
//! link (and a dangling one), a hard link, `-`, /dev/full, a directory, a block device,
//! a socket — under `draw -o`, `regulate --plot` and `sweep -o`; `place -o` as an atomic
//! directory with names that cannot collide; signals during a long `sweep -o`; and a
//! closed standard output.

mod common;

use std::os::unix::fs::{FileTypeExt as _, MetadataExt as _};
use std::os::unix::process::CommandExt as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Duration;

use common::limits::{Measured, run_measured};

/// A generous bound for one small run (each takes well under a second in release): a
/// run that hangs — on a FIFO without a reader, say — fails the test instead of the
/// suite.
const RUN_LIMIT: Duration = Duration::from_secs(60);

fn graspc() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_graspc"));
    c.current_dir(env!("CARGO_MANIFEST_DIR"));
    c
}

fn run(args: &[&str]) -> Measured {
    run_measured(graspc().args(args), RUN_LIMIT)
}

fn is_root() -> bool {
    // SAFETY: geteuid has no preconditions
    unsafe { libc::geteuid() == 0 }
}

/// The three writers, each writing a small output to `path`.
#[derive(Clone, Copy, Debug)]
enum Writer {
    Draw,
    Plot,
    Sweep,
}

const WRITERS: [Writer; 3] = [Writer::Draw, Writer::Plot, Writer::Sweep];

impl Writer {
    fn args(self, path: &str) -> Vec<String> {
        let v: Vec<&str> = match self {
            Writer::Draw => vec!["draw", "rrr2d", "-o", path],
            Writer::Plot => vec![
                "regulate",
                "rrr2d",
                "--target",
                "7.1929,5.4196,0.0115,0,0.1429,0",
                "--vary",
                "kq",
                "--plot",
                path,
            ],
            Writer::Sweep => vec!["sweep", "rrr2d", "--grid", "sigma1=0:0.6:3", "-o", path],
        };
        v.into_iter().map(String::from).collect()
    }

    fn run(self, path: &Path) -> Measured {
        let p = path.to_str().expect("utf-8 path");
        run_measured(graspc().args(self.args(p)), RUN_LIMIT)
    }

    /// Whether `bytes` are this writer's whole output.
    fn complete(self, bytes: &[u8]) -> bool {
        let s = String::from_utf8_lossy(bytes);
        match self {
            Writer::Draw | Writer::Plot => s.contains("<svg") && s.trim_end().ends_with("</svg>"),
            Writer::Sweep => {
                let lines: Vec<&str> = s.lines().collect();
                lines.len() == 3
                    && lines
                        .iter()
                        .all(|l| serde_json::from_str::<serde_json::Value>(l).is_ok())
            }
        }
    }
}

fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .expect("read the directory")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

fn ok(m: &Measured, what: &str) {
    assert_eq!(m.code, Some(0), "{what}: {}", m.stderr_text());
}

fn mknod(path: &Path, kind: libc::mode_t, major: u32, minor: u32) -> bool {
    let c = std::ffi::CString::new(path.to_str().expect("utf-8")).expect("no NUL");
    // SAFETY: a valid path; mknod creates a node and touches nothing else
    unsafe { libc::mknod(c.as_ptr(), kind | 0o666, libc::makedev(major, minor)) == 0 }
}

fn mkfifo(path: &Path) {
    let c = std::ffi::CString::new(path.to_str().expect("utf-8")).expect("no NUL");
    // SAFETY: a valid path
    assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o644) }, 0, "mkfifo");
}

// ---------------------------------------------------------------- file types

#[test]
fn a_character_device_is_written_through_and_stays_a_device() {
    if !is_root() {
        eprintln!("skipped: making a character device needs root (CI runs as root)");
        return;
    }
    for w in WRITERS {
        let d = tempfile::tempdir().expect("temp dir");
        let dev = d.path().join("null");
        // c 1 3: the null device
        assert!(mknod(&dev, libc::S_IFCHR, 1, 3), "mknod c 1 3");
        let rdev = std::fs::metadata(&dev).expect("stat").rdev();
        let m = w.run(&dev);
        ok(&m, &format!("{w:?} -o a null device"));
        let md = std::fs::symlink_metadata(&dev).expect("stat");
        assert!(
            md.file_type().is_char_device(),
            "{w:?}: the device was replaced"
        );
        assert_eq!(md.rdev(), rdev, "{w:?}: another device");
        assert_eq!(
            names(d.path()),
            ["null"],
            "{w:?}: a temporary file was left"
        );
    }
    // and the system's /dev/null itself
    let m = Writer::Draw.run(Path::new("/dev/null"));
    ok(&m, "draw -o /dev/null");
    assert!(
        std::fs::symlink_metadata("/dev/null")
            .expect("stat")
            .file_type()
            .is_char_device()
    );
}

#[test]
fn a_fifo_is_written_through_to_its_reader() {
    for w in WRITERS {
        let d = tempfile::tempdir().expect("temp dir");
        let fifo = d.path().join("pipe");
        mkfifo(&fifo);
        let f = fifo.clone();
        // the reader: opening blocks until graspc opens the FIFO for writing
        let reader = std::thread::spawn(move || std::fs::read(&f).expect("read the FIFO"));
        let m = w.run(&fifo);
        ok(&m, &format!("{w:?} -o a FIFO"));
        let got = reader.join().expect("reader");
        assert!(
            w.complete(&got),
            "{w:?}: the reader got {} bytes: {}",
            got.len(),
            String::from_utf8_lossy(&got[..got.len().min(200)])
        );
        assert!(
            std::fs::symlink_metadata(&fifo)
                .expect("stat")
                .file_type()
                .is_fifo(),
            "{w:?}: the FIFO was replaced"
        );
        assert_eq!(names(d.path()), ["pipe"], "{w:?}");
    }
}

#[test]
fn a_symlink_is_followed_and_stays_a_link() {
    for w in WRITERS {
        let d = tempfile::tempdir().expect("temp dir");
        let real = d.path().join("real.out");
        std::fs::write(&real, "old\n").expect("write");
        let link = d.path().join("link.out");
        std::os::unix::fs::symlink("real.out", &link).expect("symlink");
        // a chain of two links ends at the same file
        let link2 = d.path().join("link2.out");
        std::os::unix::fs::symlink(&link, &link2).expect("symlink");
        let m = w.run(&link2);
        ok(&m, &format!("{w:?} -o a link to a link"));
        for l in [&link, &link2] {
            assert!(
                std::fs::symlink_metadata(l)
                    .expect("stat")
                    .file_type()
                    .is_symlink(),
                "{w:?}: {} was replaced",
                l.display()
            );
        }
        assert_eq!(
            std::fs::read_link(&link).expect("readlink"),
            Path::new("real.out")
        );
        let got = std::fs::read(&real).expect("read");
        assert!(w.complete(&got), "{w:?}: the link's target was not written");
        assert_eq!(
            names(d.path()),
            ["link.out", "link2.out", "real.out"],
            "{w:?}"
        );
    }
}

#[test]
fn a_dangling_symlink_creates_its_target() {
    for w in WRITERS {
        let d = tempfile::tempdir().expect("temp dir");
        std::fs::create_dir(d.path().join("sub")).expect("mkdir");
        let link = d.path().join("link.out");
        std::os::unix::fs::symlink("sub/new.out", &link).expect("symlink");
        let m = w.run(&link);
        ok(&m, &format!("{w:?} -o a dangling link"));
        assert!(
            std::fs::symlink_metadata(&link)
                .expect("stat")
                .file_type()
                .is_symlink()
        );
        let target = d.path().join("sub/new.out");
        let md = std::fs::symlink_metadata(&target).expect("the target was created");
        assert!(md.is_file());
        assert_eq!(md.mode() & 0o777, 0o644, "a new file is 0644");
        assert!(w.complete(&std::fs::read(&target).expect("read")), "{w:?}");
        assert_eq!(names(&d.path().join("sub")), ["new.out"], "{w:?}");
    }
    // a loop of links is a named error
    let d = tempfile::tempdir().expect("temp dir");
    let (a, b) = (d.path().join("a.svg"), d.path().join("b.svg"));
    std::os::unix::fs::symlink(&b, &a).expect("symlink");
    std::os::unix::fs::symlink(&a, &b).expect("symlink");
    let m = Writer::Draw.run(&a);
    assert_eq!(m.code, Some(2), "{}", m.stderr_text());
    assert!(
        m.stderr_text().contains("symbolic links"),
        "{}",
        m.stderr_text()
    );
}

#[test]
fn a_hard_link_is_replaced_under_its_name_and_its_other_names_keep_the_old_contents() {
    for w in WRITERS {
        let d = tempfile::tempdir().expect("temp dir");
        let a = d.path().join("a.out");
        let b = d.path().join("b.out");
        std::fs::write(&a, "old\n").expect("write");
        std::fs::hard_link(&a, &b).expect("link");
        let m = w.run(&a);
        ok(&m, &format!("{w:?} -o a hard link"));
        assert!(w.complete(&std::fs::read(&a).expect("read")), "{w:?}");
        assert_eq!(std::fs::read_to_string(&b).expect("read"), "old\n", "{w:?}");
        let (ma, mb) = (
            std::fs::metadata(&a).expect("stat"),
            std::fs::metadata(&b).expect("stat"),
        );
        assert_ne!(ma.ino(), mb.ino(), "{w:?}: still one file");
        assert_eq!((ma.nlink(), mb.nlink()), (1, 1), "{w:?}");
        assert_eq!(names(d.path()), ["a.out", "b.out"], "{w:?}");
    }
}

#[test]
fn a_regular_file_keeps_its_permissions() {
    use std::os::unix::fs::PermissionsExt as _;
    let d = tempfile::tempdir().expect("temp dir");
    let f = d.path().join("p.svg");
    std::fs::write(&f, "old\n").expect("write");
    std::fs::set_permissions(&f, std::fs::Permissions::from_mode(0o640)).expect("chmod");
    ok(&Writer::Draw.run(&f), "draw");
    let md = std::fs::metadata(&f).expect("stat");
    assert_eq!(md.mode() & 0o777, 0o640);
    assert!(Writer::Draw.complete(&std::fs::read(&f).expect("read")));
}

#[test]
fn dash_is_standard_output() {
    for w in WRITERS {
        let m = w.run(Path::new("-"));
        ok(&m, &format!("{w:?} -o -"));
        let out = m.stdout_text();
        match w {
            // regulate prints its answer after the plot
            Writer::Plot => {
                let end = out.find("</svg>").expect("the plot on stdout") + "</svg>".len();
                assert!(Writer::Plot.complete(&out.as_bytes()[..end]), "{out}");
            }
            _ => assert!(w.complete(&m.stdout), "{w:?}: stdout: {out}"),
        }
        assert!(
            !m.stderr_text().contains("wrote -"),
            "{w:?}: {}",
            m.stderr_text()
        );
    }
    assert!(
        !Path::new(env!("CARGO_MANIFEST_DIR")).join("-").exists(),
        "a file named `-` was written"
    );
    // codegen to a file takes `-` as well
    let m = run(&["codegen", "models/rrr2d", "-o", "-"]);
    ok(&m, "codegen -o -");
    assert!(m.stdout_text().contains("fn "), "{}", m.stdout_text());
}

#[test]
fn dev_full_is_an_output_error_with_exit_2() {
    for w in WRITERS {
        let m = w.run(Path::new("/dev/full"));
        assert_eq!(m.code, Some(2), "{w:?}: {}", m.stderr_text());
        let e = m.stderr_text();
        assert!(
            e.contains("cannot write /dev/full") && e.contains("No space left"),
            "{w:?}: {e}"
        );
    }
    // the kind, where the command prints JSON
    let mut a = Writer::Plot.args("/dev/full");
    a.push("--json".into());
    let m = run_measured(graspc().args(&a), RUN_LIMIT);
    assert_eq!(m.code, Some(2));
    let v: serde_json::Value = serde_json::from_slice(&m.stdout).expect("JSON");
    assert_eq!(v["error"]["kind"], "output", "{v}");
    assert!(
        std::fs::symlink_metadata("/dev/full")
            .expect("stat")
            .file_type()
            .is_char_device()
    );
}

#[test]
fn a_directory_a_block_device_and_a_socket_are_refused_and_kept() {
    let d = tempfile::tempdir().expect("temp dir");
    let dir = d.path().join("adir");
    std::fs::create_dir(&dir).expect("mkdir");
    let sock = d.path().join("sock");
    let _listener = std::os::unix::net::UnixListener::bind(&sock).expect("bind");
    let mut cases: Vec<(PathBuf, &str)> = vec![(dir.clone(), "a directory"), (sock, "a socket")];
    if is_root() {
        let blk = d.path().join("blk");
        // b 7 200: a loop device number; the node is never opened
        assert!(mknod(&blk, libc::S_IFBLK, 7, 200), "mknod b");
        cases.push((blk, "a block device"));
    }
    for (p, what) in &cases {
        for w in WRITERS {
            let m = w.run(p);
            assert_eq!(m.code, Some(2), "{w:?} -o {what}: {}", m.stderr_text());
            let e = m.stderr_text();
            assert!(
                e.contains(&format!("it is {what}")) && e.contains(&*p.to_string_lossy()),
                "{w:?}: {e}"
            );
        }
    }
    assert!(
        names(&dir).is_empty(),
        "something was written into the directory"
    );
    let mut expect = vec!["adir", "sock"];
    if is_root() {
        expect.insert(1, "blk");
        assert!(
            std::fs::symlink_metadata(d.path().join("blk"))
                .expect("stat")
                .file_type()
                .is_block_device()
        );
    }
    assert_eq!(names(d.path()), expect);
    assert!(
        std::fs::symlink_metadata(d.path().join("sock"))
            .expect("stat")
            .file_type()
            .is_socket()
    );
}

// ---------------------------------------------------------------- directory outputs

#[test]
fn directory_outputs_refuse_dash() {
    let m = run(&[
        "place", "rrr2d", "--object", "sphere", "--radius", "25", "-o", "-", "--json",
    ]);
    assert_eq!(m.code, Some(2), "{}", m.stderr_text());
    let v: serde_json::Value = serde_json::from_slice(&m.stdout).expect("JSON");
    assert_eq!(v["error"]["kind"], "usage", "{v}");
    assert!(
        m.stderr_text().contains("standard output"),
        "{}",
        m.stderr_text()
    );
    let m = run(&["paper", "--figures", "-", "--json"]);
    assert_eq!(m.code, Some(2), "{}", m.stderr_text());
    let v: serde_json::Value = serde_json::from_slice(&m.stdout).expect("JSON");
    assert_eq!(v["error"]["kind"], "usage", "{v}");
    assert!(!Path::new(env!("CARGO_MANIFEST_DIR")).join("-").exists());
}

#[test]
fn figures_into_a_file_is_an_output_error() {
    let d = tempfile::tempdir().expect("temp dir");
    let f = d.path().join("figs");
    std::fs::write(&f, "a file\n").expect("write");
    let m = run(&["paper", "--figures", f.to_str().expect("utf-8"), "--json"]);
    assert_eq!(m.code, Some(2), "{}", m.stderr_text());
    let v: serde_json::Value = serde_json::from_slice(&m.stdout).expect("JSON");
    assert_eq!(v["error"]["kind"], "output", "{v}");
    assert_eq!(std::fs::read_to_string(&f).expect("read"), "a file\n");
}

/// A copy of rrr2d whose URDF is `sub/model.toml` (padded with a comment of `pad`
/// bytes), in `dir/name`.
fn rrr2d_urdf_named_model_toml(dir: &Path, name: &str, pad: usize) -> PathBuf {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("models/rrr2d");
    let m = dir.join(name);
    std::fs::create_dir_all(m.join("sub")).expect("mkdir");
    let toml = std::fs::read_to_string(src.join("model.toml")).expect("read");
    assert!(toml.contains("urdf = \"rrr2d.urdf\""));
    std::fs::write(
        m.join("model.toml"),
        toml.replace("urdf = \"rrr2d.urdf\"", "urdf = \"sub/model.toml\""),
    )
    .expect("write");
    let urdf = std::fs::read_to_string(src.join("rrr2d.urdf")).expect("read");
    let urdf = if pad > 0 {
        urdf.replacen(
            "<robot",
            &format!("<!-- {} -->\n<robot", "x".repeat(pad)),
            1,
        )
    } else {
        urdf
    };
    std::fs::write(m.join("sub/model.toml"), urdf).expect("write");
    m
}

fn place(model: &Path, out: &Path) -> Command {
    let mut c = graspc();
    c.args([
        "place",
        model.to_str().expect("utf-8"),
        "--object",
        "sphere",
        "--radius",
        "25",
        "-o",
        out.to_str().expect("utf-8"),
        "--json",
    ]);
    c
}

fn hidden(dir: &Path) -> Vec<String> {
    names(dir)
        .into_iter()
        .filter(|n| n.starts_with('.'))
        .collect()
}

#[test]
fn place_writes_its_directory_whole_with_names_that_cannot_collide() {
    let d = tempfile::tempdir().expect("temp dir");
    let model = rrr2d_urdf_named_model_toml(d.path(), "src_model", 0);
    let out = d.path().join("placed");
    let m = run_measured(&mut place(&model, &out), RUN_LIMIT);
    ok(&m, "place -o");
    // the URDF copy is model.urdf: it did not overwrite the placed model.toml
    assert_eq!(names(&out), ["model.toml", "model.urdf"]);
    let placed = std::fs::read_to_string(out.join("model.toml")).expect("read");
    assert!(placed.starts_with("# Placed by `graspc place`"), "{placed}");
    assert!(placed.contains("urdf = \"model.urdf\""), "{placed}");
    assert_eq!(
        std::fs::read(out.join("model.urdf")).expect("read"),
        std::fs::read(model.join("sub/model.toml")).expect("read")
    );
    let v: serde_json::Value = serde_json::from_slice(&m.stdout).expect("JSON");
    assert_ne!(v["solves"], false, "the placed model does not solve: {v}");
    // placed again over its own earlier output: replaced whole, nothing left beside it
    std::fs::write(out.join("stale.txt"), "from before\n").expect("write");
    ok(
        &run_measured(&mut place(&model, &out), RUN_LIMIT),
        "place again",
    );
    assert_eq!(names(&out), ["model.toml", "model.urdf"]);
    assert!(hidden(d.path()).is_empty(), "left: {:?}", names(d.path()));
    // a directory that is not a place output is refused before any work, untouched
    let other = d.path().join("mine");
    std::fs::create_dir(&other).expect("mkdir");
    std::fs::write(other.join("notes.txt"), "keep me\n").expect("write");
    let m = run_measured(&mut place(&model, &other), RUN_LIMIT);
    assert_eq!(m.code, Some(2), "{}", m.stderr_text());
    let v: serde_json::Value = serde_json::from_slice(&m.stdout).expect("JSON");
    assert_eq!(v["error"]["kind"], "output", "{v}");
    assert_eq!(names(&other), ["notes.txt"]);
    // nor is a file, nor the model's own directory
    let file = d.path().join("afile");
    std::fs::write(&file, "x").expect("write");
    let m = run_measured(&mut place(&model, &file), RUN_LIMIT);
    assert_eq!(m.code, Some(2), "{}", m.stderr_text());
    assert_eq!(std::fs::read_to_string(&file).expect("read"), "x");
    let m = run_measured(&mut place(&model, &model), RUN_LIMIT);
    assert_eq!(m.code, Some(2), "{}", m.stderr_text());
    assert_eq!(names(&model), ["model.toml", "sub"]);
    // a link to the output directory is followed; the link stays
    let link = d.path().join("placed_link");
    std::os::unix::fs::symlink("placed", &link).expect("symlink");
    ok(
        &run_measured(&mut place(&model, &link), RUN_LIMIT),
        "place -o a link",
    );
    assert!(
        std::fs::symlink_metadata(&link)
            .expect("stat")
            .file_type()
            .is_symlink()
    );
    assert_eq!(names(&out), ["model.toml", "model.urdf"]);
    assert!(hidden(d.path()).is_empty(), "left: {:?}", names(d.path()));
}

/// A file size limit for the child (`RLIMIT_FSIZE`), with SIGXFSZ ignored so that a
/// write past it fails with EFBIG as a full disk fails a write: the placed model.toml
/// (about 2 KB) fits, the padded URDF copy does not.
fn limit_file_size(c: &mut Command, bytes: u64) {
    // SAFETY: setrlimit and signal are async-signal-safe; nothing else runs in the child
    unsafe {
        c.pre_exec(move || {
            let l = libc::rlimit {
                rlim_cur: bytes,
                rlim_max: bytes,
            };
            if libc::setrlimit(libc::RLIMIT_FSIZE, &l) != 0 {
                return Err(std::io::Error::last_os_error());
            }
            libc::signal(libc::SIGXFSZ, libc::SIG_IGN);
            Ok(())
        });
    }
}

#[test]
fn a_place_that_fails_during_the_urdf_copy_leaves_the_old_directory() {
    let d = tempfile::tempdir().expect("temp dir");
    // the URDF padded to 100 kB; the limit 32 kB, more than the placed model.toml
    let model = rrr2d_urdf_named_model_toml(d.path(), "src_model", 100_000);
    let out = d.path().join("placed");
    ok(
        &run_measured(&mut place(&model, &out), RUN_LIMIT),
        "first place",
    );
    let before: Vec<(String, Vec<u8>)> = names(&out)
        .into_iter()
        .map(|n| {
            let b = std::fs::read(out.join(&n)).expect("read");
            (n, b)
        })
        .collect();
    let mut c = place(&model, &out);
    limit_file_size(&mut c, 32 * 1024);
    let m = run_measured(&mut c, RUN_LIMIT);
    assert_eq!(m.code, Some(2), "{}", m.stderr_text());
    let v: serde_json::Value = serde_json::from_slice(&m.stdout).expect("JSON");
    assert_eq!(v["error"]["kind"], "output", "{v}");
    let msg = v["error"]["message"].as_str().unwrap_or_default();
    assert!(
        msg.contains("model.urdf"),
        "the failed file is named: {msg}"
    );
    let after: Vec<(String, Vec<u8>)> = names(&out)
        .into_iter()
        .map(|n| {
            let b = std::fs::read(out.join(&n)).expect("read");
            (n, b)
        })
        .collect();
    assert_eq!(before, after, "the old output directory changed");
    assert!(hidden(d.path()).is_empty(), "left: {:?}", names(d.path()));
    // and with no old directory, none is left
    let fresh = d.path().join("fresh");
    let mut c = place(&model, &fresh);
    limit_file_size(&mut c, 32 * 1024);
    let m = run_measured(&mut c, RUN_LIMIT);
    assert_eq!(m.code, Some(2), "{}", m.stderr_text());
    assert!(!fresh.exists());
    assert!(hidden(d.path()).is_empty(), "left: {:?}", names(d.path()));
}

#[test]
fn a_failed_write_of_a_file_leaves_the_old_file_and_no_temporary() {
    // the same file size limit under every writer: an output error naming the file
    for named in [false, true] {
        for w in WRITERS {
            let d = tempfile::tempdir().expect("temp dir");
            let f = d.path().join("out.file");
            std::fs::write(&f, "old\n").expect("write");
            let mut c = graspc();
            c.args(w.args(f.to_str().expect("utf-8")));
            if named {
                c.env(graspc_cli::output::NAMED_TEMPORARY_VAR, "1");
            }
            // 100 bytes: smaller than any of the three outputs
            limit_file_size(&mut c, 100);
            let m = run_measured(&mut c, RUN_LIMIT);
            assert_eq!(m.code, Some(2), "{w:?}: {}", m.stderr_text());
            assert!(
                m.stderr_text()
                    .contains(&format!("cannot write {}", f.display())),
                "{w:?}: {}",
                m.stderr_text()
            );
            assert_eq!(std::fs::read_to_string(&f).expect("read"), "old\n");
            assert_eq!(names(d.path()), ["out.file"], "{w:?} (named {named})");
        }
    }
}

// ---------------------------------------------------------------- signals

/// A `sweep -o` long enough to be interrupted: 50 000 rrr2d cases on one thread take
/// 20–35 s on this project's shared machine (1 400–2 400 cases/s measured); the signal
/// comes about a second after the output is open, and the run's memory stays small.
fn long_sweep(out: &Path, named: bool, ignore_hup: bool) -> std::process::Child {
    let mut c = graspc();
    c.args([
        "sweep",
        "rrr2d",
        "--grid",
        "sigma1=0:0.6:50000",
        "--jobs",
        "1",
        "-o",
        out.to_str().expect("utf-8"),
    ])
    .stdin(Stdio::null())
    .stdout(Stdio::null())
    .stderr(Stdio::piped());
    if named {
        c.env(graspc_cli::output::NAMED_TEMPORARY_VAR, "1");
    }
    // the default dispositions, whatever the test runner inherited (a script's
    // background job ignores SIGINT), and SIGHUP ignored when asked, as `nohup` does
    // SAFETY: signal is async-signal-safe; nothing else runs in the child
    unsafe {
        c.pre_exec(move || {
            for s in [libc::SIGINT, libc::SIGTERM, libc::SIGHUP] {
                libc::signal(s, libc::SIG_DFL);
            }
            if ignore_hup {
                libc::signal(libc::SIGHUP, libc::SIG_IGN);
            }
            Ok(())
        });
    }
    c.spawn().expect("spawn")
}

fn wait_with_limit(child: &mut std::process::Child, limit: Duration) -> std::process::ExitStatus {
    let t0 = std::time::Instant::now();
    loop {
        if let Some(s) = child.try_wait().expect("wait") {
            return s;
        }
        if t0.elapsed() > limit {
            let _ = child.kill();
            panic!("the interrupted run did not end within {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// Wait (at most 20 s: the model load and the grid take well under a second alone)
/// until the process `pid` has a file in `dir` open, named or unnamed (an `O_TMPFILE`
/// shows in /proc as `DIR/#INODE (deleted)`).
fn wait_for_open_output(pid: u32, dir: &Path) {
    let t0 = std::time::Instant::now();
    let dir = dir.to_string_lossy().into_owned();
    while t0.elapsed() < Duration::from_secs(20) {
        if let Ok(fds) = std::fs::read_dir(format!("/proc/{pid}/fd")) {
            for fd in fds.flatten() {
                if let Ok(t) = std::fs::read_link(fd.path())
                    && t.to_string_lossy().starts_with(&dir)
                {
                    return;
                }
            }
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    panic!("the sweep did not open its output within 20 s");
}

fn interrupt(sig: libc::c_int, named: bool) {
    let d = tempfile::tempdir().expect("temp dir");
    let f = d.path().join("study.jsonl");
    std::fs::write(&f, "old\n").expect("write");
    let mut child = long_sweep(&f, named, false);
    // the signal handlers are installed when the output opens: wait for that
    wait_for_open_output(child.id(), d.path());
    std::thread::sleep(Duration::from_secs(1));
    assert!(
        child.try_wait().expect("wait").is_none(),
        "the sweep ended before the signal: make it longer"
    );
    // the temporary file is named while the run goes on, or has no name at all
    let during = hidden(d.path());
    if named {
        assert_eq!(during.len(), 1, "no named temporary: {:?}", names(d.path()));
    } else {
        assert!(
            during.is_empty(),
            "an unnamed temporary has a name: {during:?}"
        );
    }
    // SAFETY: signalling our own child
    assert_eq!(unsafe { libc::kill(child.id() as libc::pid_t, sig) }, 0);
    let status = wait_with_limit(&mut child, Duration::from_secs(20));
    if sig == libc::SIGKILL {
        assert!(status.code().is_none(), "{status:?}");
    } else {
        assert_eq!(status.code(), Some(128 + sig), "{status:?}");
    }
    assert_eq!(std::fs::read_to_string(&f).expect("read"), "old\n");
    assert_eq!(
        names(d.path()),
        ["study.jsonl"],
        "signal {sig}: a temporary file was left"
    );
}

#[test]
fn sigint_during_a_sweep_removes_the_named_temporary_and_exits_130() {
    interrupt(libc::SIGINT, true);
}

#[test]
fn sigterm_during_a_sweep_removes_the_named_temporary_and_exits_143() {
    interrupt(libc::SIGTERM, true);
}

#[test]
fn sighup_during_a_sweep_removes_the_named_temporary_and_exits_129() {
    interrupt(libc::SIGHUP, true);
}

#[test]
fn sigint_during_a_sweep_with_an_unnamed_temporary_exits_130() {
    interrupt(libc::SIGINT, false);
}

#[test]
fn sigkill_during_a_sweep_leaves_nothing_with_an_unnamed_temporary() {
    interrupt(libc::SIGKILL, false);
}

#[test]
fn a_sighup_ignored_at_the_start_stays_ignored() {
    // `nohup graspc sweep ... -o F &`: a hangup must not end the run
    let d = tempfile::tempdir().expect("temp dir");
    let f = d.path().join("study.jsonl");
    std::fs::write(&f, "old\n").expect("write");
    let mut child = long_sweep(&f, true, true);
    wait_for_open_output(child.id(), d.path());
    let pid = child.id() as libc::pid_t;
    // SAFETY: signalling our own child
    assert_eq!(unsafe { libc::kill(pid, libc::SIGHUP) }, 0);
    std::thread::sleep(Duration::from_millis(500));
    assert!(
        child.try_wait().expect("wait").is_none(),
        "an ignored SIGHUP ended the run"
    );
    // SAFETY: as above
    assert_eq!(unsafe { libc::kill(pid, libc::SIGTERM) }, 0);
    let status = wait_with_limit(&mut child, Duration::from_secs(20));
    assert_eq!(status.code(), Some(128 + libc::SIGTERM), "{status:?}");
    assert_eq!(std::fs::read_to_string(&f).expect("read"), "old\n");
    assert_eq!(names(d.path()), ["study.jsonl"]);
}

// ---------------------------------------------------------------- closed stdout

fn with_stdout_closed(args: &[&str]) -> Measured {
    let mut c = graspc();
    c.args(args);
    // SAFETY: close is async-signal-safe; it runs in the child before exec
    unsafe {
        c.pre_exec(|| {
            libc::close(1);
            Ok(())
        });
    }
    run_measured(&mut c, RUN_LIMIT)
}

#[test]
fn a_closed_stdout_fails_a_command_that_prints_its_answer() {
    for args in [
        vec!["compliance", "rrr2d"],
        vec!["compliance", "rrr2d", "--json"],
        vec!["draw", "rrr2d", "-o", "-"],
        vec!["sweep", "rrr2d", "--grid", "sigma1=0:0.6:3"],
    ] {
        let m = with_stdout_closed(&args);
        assert_eq!(m.code, Some(2), "{args:?}: {}", m.stderr_text());
        let e = m.stderr_text();
        assert!(
            e.contains("standard output") && e.contains("Bad file descriptor"),
            "{args:?}: {e}"
        );
    }
    // a command whose output goes to a file does not need stdout
    let d = tempfile::tempdir().expect("temp dir");
    let f = d.path().join("g.svg");
    let m = with_stdout_closed(&["draw", "rrr2d", "-o", f.to_str().expect("utf-8")]);
    ok(&m, "draw -o FILE >&-");
    assert!(Writer::Draw.complete(&std::fs::read(&f).expect("read")));
    // and stdout on /dev/null is not closed
    let s = graspc()
        .args(["compliance", "rrr2d"])
        .stdin(Stdio::null())
        .stdout(std::fs::File::create("/dev/null").expect("open /dev/null"))
        .stderr(Stdio::null())
        .status()
        .expect("run");
    assert_eq!(s.code(), Some(0), "compliance >/dev/null");
}
