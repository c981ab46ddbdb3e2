//! Every FMU crate has one shape: `src/lib.rs` (documentation and export), `src/model.rs`
//! (the physics or the control law, which never names the FMI layer), `src/fmu.rs` (the FMI
//! face) and `tests/golden.rs` with its reference files in `tests/golden/`. The model's own
//! unit tests (`tests.rs` files, code after `#[cfg(test)]`) may drive it through the face.

use std::path::{Path, PathBuf};

/// `path` and, if it is a folder's module file, every `.rs` file of its folder too
/// (`model.rs` with `model/`).
fn module_files(path: &Path) -> Vec<PathBuf> {
    let mut out = vec![path.to_path_buf()];
    let dir = path.with_extension("");
    let mut stack = vec![dir];
    while let Some(d) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        for e in entries {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.push(p);
            }
        }
    }
    out
}

#[test]
fn every_fmu_crate_has_lib_model_fmu_and_a_golden_run_and_its_model_names_no_fmi() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut crates: Vec<String> = std::fs::read_dir(&root)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with("fmu-"))
        .collect();
    crates.sort();
    assert_eq!(crates.len(), 6, "{crates:?}");
    let mut problems = Vec::new();
    for c in &crates {
        let dir = root.join(c);
        for f in [
            "src/lib.rs",
            "src/model.rs",
            "src/fmu.rs",
            "tests/golden.rs",
        ] {
            if !dir.join(f).is_file() {
                problems.push(format!("{c}: no {f}"));
            }
        }
        let golden = std::fs::read_dir(dir.join("tests/golden")).map_or(0, |d| d.count());
        if golden == 0 {
            problems.push(format!("{c}: no reference file in tests/golden/"));
        }
        for file in module_files(&dir.join("src/model.rs")) {
            if file.file_name().is_some_and(|n| n == "tests.rs") {
                continue;
            }
            let Ok(text) = std::fs::read_to_string(&file) else {
                continue;
            };
            let code = text.split("#[cfg(test)]").next().unwrap_or("");
            for (n, line) in code.lines().enumerate() {
                let code = line.split("//").next().unwrap_or("");
                if ["fmi_core", "fmi2::", "fmi3::", "Values"]
                    .iter()
                    .any(|w| code.contains(w))
                {
                    problems.push(format!("{}:{}: {}", file.display(), n + 1, line.trim()));
                }
            }
        }
    }
    assert!(problems.is_empty(), "{problems:#?}");
}

/// One way to declare: every FMU face declares its variables in one `fmi_core::variables!`
/// struct `Vars` (the model's `type Vars = Vars`), and reads and writes values through the
/// handles, never by indexing a value store with a reference.
#[test]
fn every_fmu_face_declares_one_vars_and_indexes_no_store() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut problems = Vec::new();
    let mut faces = 0;
    for e in std::fs::read_dir(&root).unwrap() {
        let dir = e.unwrap().path();
        let name = dir.file_name().unwrap().to_string_lossy().into_owned();
        if !name.starts_with("fmu-") {
            continue;
        }
        faces += 1;
        let face = std::fs::read_to_string(dir.join("src/fmu.rs")).unwrap();
        if face.matches("pub struct Vars;").count() != 1 || !face.contains("type Vars = Vars;") {
            problems.push(format!(
                "{name}: src/fmu.rs declares no one variables! struct Vars"
            ));
        }
        // The face, and every source file of the crate but the model's (which names no FMI).
        let mut files = module_files(&dir.join("src/fmu.rs"));
        for f in std::fs::read_dir(dir.join("src")).unwrap() {
            let f = f.unwrap().path();
            let stem = f.file_stem().unwrap().to_string_lossy().into_owned();
            let rust = f.extension().is_some_and(|x| x == "rs");
            if rust && !stem.starts_with("tests") && !["fmu", "model"].contains(&stem.as_str()) {
                files.push(f);
            }
        }
        for file in files {
            let text = std::fs::read_to_string(&file).unwrap();
            let code = text.split("#[cfg(test)]").next().unwrap_or("");
            for (n, line) in code.lines().enumerate() {
                let code = line.split("//").next().unwrap_or("");
                let indexes = [".real[", ".integer[", ".boolean[", ".string["]
                    .iter()
                    .any(|w| code.contains(w));
                if indexes || code.contains("_vr(") {
                    problems.push(format!("{}:{}: {}", file.display(), n + 1, line.trim()));
                }
            }
        }
    }
    assert_eq!(faces, 6);
    assert!(problems.is_empty(), "{problems:#?}");
}
