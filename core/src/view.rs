//! The interactive 3D view of a [`Scene`]: one self-contained HTML page (the viewer,
//! three.js bundled by esbuild from `viewer/src/main.js` into `viewer/dist/viewer.js`,
//! and the scene's JSON, both inlined; a Content-Security-Policy that allows no network
//! request), with orbit/zoom/pan, a checkbox per layer (links, labels, object, frames,
//! forces, cones, ellipsoid), camera presets of `graspc draw`'s views, a PNG export and,
//! with several frames, a slider.
//!
//! The URL's fragment sets the initial state: `#hide=object,cones&frame=3&view=x-z`
//! (layers hidden, the frame shown, 0-based, and a camera preset). The page records any
//! script error and `console.error` in `<pre id="graspc-errors">` and sets
//! `data-status` on `<body>` to `ready` once the scene is drawn (or `error`).

use crate::scene::Scene;

/// The viewer bundle (three.js r187 and the viewer, minified; MIT licence of three.js in
/// `viewer/dist/THREE-LICENSE`).
pub const BUNDLE: &str = include_str!("../../viewer/dist/viewer.js");

/// The layers the page can toggle (the checkbox names and the `hide=` values).
pub const LAYERS: [&str; 7] = [
    "links",
    "labels",
    "object",
    "frames",
    "forces",
    "cones",
    "ellipsoid",
];

fn escape_html(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The page of `scene`.
pub fn html(scene: &Scene) -> String {
    // `</` cannot close the script element inside the JSON: written as `<\/` (the same
    // string in JSON)
    let json = serde_json::to_string(scene)
        .unwrap_or_else(|_| "null".into())
        .replace("</", "<\\/");
    let bundle = BUNDLE.replace("</script", "<\\/script");
    format!(
        r#"<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta http-equiv="Content-Security-Policy" content="default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src data: blob:">
<meta name="viewport" content="width=device-width, initial-scale=1">
<meta name="generator" content="graspc view">
<title>{title}</title>
<style>
html, body {{ margin: 0; height: 100%; overflow: hidden; background: {bg}; font: 13px sans-serif; }}
#graspc-canvas {{ position: fixed; inset: 0; width: 100%; height: 100%; display: block; }}
#graspc-panel {{ position: fixed; top: 8px; left: 8px; background: rgba(255,255,255,0.88); border: 1px solid #bbb; border-radius: 4px; padding: 6px 8px; max-width: 300px; }}
#graspc-panel label {{ display: block; }}
#graspc-panel .title {{ font-weight: bold; margin-bottom: 4px; }}
#graspc-panel button {{ margin: 2px 2px 0 0; }}
#graspc-panel .warn {{ color: #a04000; max-height: 8em; overflow: auto; }}
#graspc-history {{ position: fixed; left: 8px; right: 8px; bottom: 8px; background: rgba(255,255,255,0.88); border: 1px solid #bbb; border-radius: 4px; padding: 4px 8px; display: none; }}
#graspc-history input {{ width: 100%; }}
#graspc-legend {{ position: fixed; top: 8px; right: 8px; background: rgba(255,255,255,0.88); border: 1px solid #bbb; border-radius: 4px; padding: 6px 8px; max-width: 280px; }}
.graspc-label {{ font: bold 12px sans-serif; padding: 0 3px; background: rgba(255,255,255,0.75); border-radius: 3px; pointer-events: none; }}
#graspc-errors {{ display: none; }}
</style>
<script>
window.__graspcErrors = [];
(function () {{
  function record(msg) {{
    window.__graspcErrors.push(String(msg));
    var pre = document.getElementById("graspc-errors");
    if (pre) {{ pre.textContent = window.__graspcErrors.join("\n"); }}
    if (document.body) {{ document.body.setAttribute("data-status", "error"); }}
    document.title = "error: " + msg;
  }}
  window.addEventListener("error", function (e) {{ record("error: " + (e.message || e)); }});
  window.addEventListener("unhandledrejection", function (e) {{ record("unhandled rejection: " + e.reason); }});
  var ce = console.error;
  console.error = function () {{
    record("console.error: " + Array.prototype.join.call(arguments, " "));
    return ce.apply(console, arguments);
  }};
}})();
</script>
</head>
<body data-status="loading">
<canvas id="graspc-canvas"></canvas>
<pre id="graspc-errors"></pre>
<script type="application/json" id="graspc-scene">{json}</script>
<script>{bundle}</script>
</body>
</html>
"#,
        title = escape_html(&scene.title),
        bg = scene.background,
    )
}
