//! The texture readers: BMP, PNG and JPEG through `decode_image`, glman's raw
//! 1D, 2D and 3D texture files through `read_raw`; any bytes give texels or
//! an error. The first byte picks the reader.
#![no_main]

use libfuzzer_sys::fuzz_target;
use shadelab_scene::{decode_image, read_raw, read_raw3d};

fuzz_target!(|data: &[u8]| {
    let Some((&which, bytes)) = data.split_first() else { return };
    match which % 4 {
        0 => drop(decode_image(bytes, Some("bmp"))),
        1 => drop(read_raw::<1>(bytes)),
        2 => drop(read_raw::<2>(bytes)),
        _ => drop(read_raw3d(bytes)),
    }
});
