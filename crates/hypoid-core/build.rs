//! Embeds every preset file of the repository's `presets/` in the binary, so
//! `--preset NAME` works from any directory and a new file needs no code change.

use std::{env, fs, path::Path};

fn main() {
    let dir = env::var("CARGO_MANIFEST_DIR").unwrap();
    let presets = format!("{dir}/../../presets");
    println!("cargo:rerun-if-changed={presets}");
    let mut names: Vec<String> = fs::read_dir(&presets)
        .expect("presets/ folder")
        .filter_map(|e| {
            let p = e.ok()?.path();
            (p.extension()? == "ron").then(|| p.file_stem()?.to_str().map(String::from))?
        })
        .collect();
    names.sort();
    let mut out = String::from("pub static EMBEDDED: &[(&str, &str)] = &[\n");
    for n in &names {
        out += &format!(
            "    ({n:?}, include_str!({:?})),\n",
            format!("{presets}/{n}.ron")
        );
    }
    out += "];\n";
    let dest = Path::new(&env::var("OUT_DIR").unwrap()).join("embedded_presets.rs");
    fs::write(dest, out).unwrap();
}
