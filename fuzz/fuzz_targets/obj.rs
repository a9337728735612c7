//! The OBJ reader: any bytes give a mesh or an error.
#![no_main]

use libfuzzer_sys::fuzz_target;
use shadelab_geometry::{ObjOptions, parse_obj_bytes};

fuzz_target!(|data: &[u8]| {
    let _ = parse_obj_bytes("fuzz.obj", data, &ObjOptions::default());
});
