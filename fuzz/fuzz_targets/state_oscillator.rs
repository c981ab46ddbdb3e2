#![no_main]
use std::sync::{Arc, OnceLock};
type M = oscillator::Oscillator;
static META: OnceLock<(Arc<fmi2::Meta>, Vec<u8>)> = OnceLock::new();
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let (meta, valid) = META.get_or_init(|| {
        let m = Arc::new(fmi2::Meta::build::<M>().expect("model table"));
        let b = stamas_fuzz::valid_blob::<M>(&m);
        (m, b)
    });
    stamas_fuzz::state::<M>(meta, valid, data);
});
