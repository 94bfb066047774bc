//! The vendored three.js (runner/engine/assets/three/, version and checksums in its VERSION file)
//! as one classic inline script: the library's CommonJS build run inside a function that supplies
//! `exports` (bound to the global `THREE`), then OrbitControls with its `import { … } from
//! 'three'` turned into `const { … } = THREE` and its `export` into a global. A classic script
//! because Chromium refuses module imports from `file://` pages; inline because it refuses to
//! read a sibling file from them too.

/// The vendored release (npm `three`).
pub const THREE_VERSION: &str = "0.160.1";

const THREE_CJS: &str = include_str!("../../../assets/three/three.cjs");
const ORBIT_CONTROLS: &str = include_str!("../../../assets/three/OrbitControls.js");
/// The viewer itself: plain JavaScript over the globals `THREE` and `PolycmcOrbitControls`.
const VIEWER_JS: &str = include_str!("../../../assets/viewer.js");

/// `<script>` elements defining `THREE`, `PolycmcOrbitControls` and starting every viewer.
pub fn scripts() -> String {
    let mut s = format!("<script>/* three.js {THREE_VERSION}, MIT licence (assets/three/LICENSE) */\n");
    s.push_str("var THREE=(function(){var exports={};\n");
    s.push_str(THREE_CJS);
    s.push_str("\nreturn exports;})();\n");
    s.push_str(&orbit_controls_classic());
    s.push_str("</script>\n<script>\n");
    s.push_str(VIEWER_JS);
    s.push_str("</script>\n");
    s
}

/// OrbitControls.js as a classic script: its single `import {…} from 'three';` becomes a
/// destructuring of `THREE`, its `export { OrbitControls };` an assignment to a global.
fn orbit_controls_classic() -> String {
    let (head, rest) = ORBIT_CONTROLS.split_once("} from 'three';").expect("OrbitControls imports from 'three'");
    let names = head.trim_start().strip_prefix("import {").expect("OrbitControls starts with its import");
    let body = rest.replace("export { OrbitControls };", "return OrbitControls;");
    format!("var PolycmcOrbitControls=(function(){{const {{{names}}} = THREE;\n{body}\n}})();\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_library_is_one_classic_script_without_module_syntax() {
        let s = scripts();
        assert!(THREE_CJS.contains(&format!("const REVISION = '{}';", THREE_VERSION.split('.').nth(1).unwrap())));
        let controls = orbit_controls_classic();
        assert!(!controls.contains("import {") && !controls.contains("export {"));
        assert!(controls.contains("const {\n\tEventDispatcher,") && controls.contains("return OrbitControls;"));
        // Nothing may end the inline script early.
        assert_eq!(s.matches("</script>").count(), 2);
    }
}
