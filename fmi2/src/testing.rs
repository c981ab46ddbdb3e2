//! Checks every FMU crate runs (the [`crate::export_fmi2!`] macro emits the test): the
//! checked-in `modelDescription/<Model>.xml` and `modelDescription/<Model>.html` (the
//! documentation page packed into the FMU) must equal what the code generates.

use crate::instance::Meta;
use crate::model::Model;
use std::path::Path;

/// Compares (or, with `STAMAS_BLESS=1`, rewrites) the checked-in files of model `M`;
/// `manifest_dir` is the FMU crate's directory (the files live in `../modelDescription/`).
pub fn check_model_description<M: Model>(manifest_dir: &str) {
    let meta: &'static Meta = Box::leak(Box::new(
        Meta::build::<M>().unwrap_or_else(|e| panic!("{}: {e}", M::INFO.model_identifier)),
    ));
    let doc = crate::doc::documentation::<M>(meta).unwrap_or_else(|e| panic!("{e}"));
    let dir = Path::new(manifest_dir).join("../modelDescription");
    let id = M::INFO.model_identifier;
    let bless = std::env::var("STAMAS_BLESS").is_ok_and(|v| v == "1");
    for (file, text) in [
        (format!("{id}.xml"), &meta.xml),
        (format!("{id}.html"), &doc),
    ] {
        let path = dir.join(&file);
        if bless {
            std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
            std::fs::write(&path, text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            continue;
        }
        let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
        if on_disk != *text {
            let line = on_disk
                .lines()
                .zip(text.lines())
                .position(|(a, b)| a != b)
                .map(|i| i + 1)
                .unwrap_or_else(|| on_disk.lines().count().min(text.lines().count()) + 1);
            panic!(
                "modelDescription/{file} differs from what the code generates (first at line \
                 {line}); if the change is intended, run `STAMAS_BLESS=1 cargo test -p <crate>` \
                 and commit the file"
            );
        }
    }
}
