#![no_main]
use std::sync::{Arc, OnceLock};
type M = oscillator::Oscillator;
static META: OnceLock<Arc<fmi2::Meta>> = OnceLock::new();
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let meta = META.get_or_init(|| Arc::new(fmi2::Meta::build::<M>().expect("model table")));
    stamas_fuzz::params::<M>(meta, data);
});
