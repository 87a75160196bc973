//! Carries the element module `dist/sepa-element.js` (SPEC §19, written by `scripts/bundle`)
//! into the extension when the checkout has it, so the wheel holds the widget's front end:
//! OUT_DIR/sepa-element.js is the module's text, or empty when it has not been bundled yet (then
//! `sepa.Widget` looks for the checkout's file at instantiation, python/sepa/widget.py).

use std::path::PathBuf;

fn main() {
    let manifest = PathBuf::from(std::env::var_os("CARGO_MANIFEST_DIR").expect("set by cargo"));
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("set by cargo"));
    let element = manifest.join("../dist/sepa-element.js");
    // A missing file counts as changed, so a later `scripts/bundle` is picked up on rebuild.
    println!("cargo:rerun-if-changed={}", element.display());
    let text = match std::fs::read_to_string(&element) {
        Ok(text) => text,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => String::new(),
        Err(e) => panic!("cannot read {}: {e}", element.display()),
    };
    std::fs::write(out.join("sepa-element.js"), text).expect("OUT_DIR is writable");
}
