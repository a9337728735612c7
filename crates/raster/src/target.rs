//! The render target: an RGBA8 colour buffer and a float depth buffer, and
//! writing it as PNG.
//!
//! [`Target`] is shadelab's one RGBA8 image type: the CPU renderer draws
//! into it, the GPU renderer's readback and a loaded PNG fill one with
//! [`Target::from_rgba8`], and comparing, resolving supersampling and
//! writing PNGs read it the same way whichever renderer made it.

use std::path::Path;

use glam::Vec4;
use rayon::prelude::*;

/// A colour and depth buffer, top row first (as images are stored; OpenGL's
/// window row 0 is the last row here).
#[derive(Debug, Clone, PartialEq)]
pub struct Target {
    width: u32,
    height: u32,
    color: Vec<[u8; 4]>,
    depth: Vec<f32>,
}

impl Target {
    /// A target cleared to `background` and depth 1 (`glClear`).
    ///
    /// # Panics
    /// If either size is 0.
    pub fn new(width: u32, height: u32, background: Vec4) -> Target {
        assert!(width > 0 && height > 0, "empty target");
        let n = width as usize * height as usize;
        // Cleared in parallel: the first touch of a fresh buffer is also
        // where its pages fault in, which is most of a clear's time.
        let clear = crate::to_rgba8(background);
        let mut color = Vec::with_capacity(n);
        let mut depth = Vec::with_capacity(n);
        rayon::join(
            || color.par_extend(rayon::iter::repeat_n(clear, n)),
            || depth.par_extend(rayon::iter::repeat_n(1.0f32, n)),
        );
        Target { width, height, color, depth }
    }

    /// A target holding `rgba` (RGBA8, top row first), its depth cleared to
    /// 1 as `glClear` leaves it: the picture of a renderer that hands back
    /// colour only (the GPU renderer's readback) or of a PNG.
    ///
    /// # Panics
    /// If either size is 0 or `rgba` does not hold `width × height` pixels.
    pub fn from_rgba8(width: u32, height: u32, rgba: Vec<u8>) -> Target {
        assert!(width > 0 && height > 0, "empty target");
        let n = width as usize * height as usize;
        assert_eq!(rgba.len(), n * 4, "pixel count");
        let color = rgba.chunks_exact(4).map(|p| [p[0], p[1], p[2], p[3]]).collect();
        Target { width, height, color, depth: vec![1.0; n] }
    }

    /// Clears colour to `background` and depth to 1 (`glClear`).
    pub fn clear(&mut self, background: Vec4) {
        let clear = crate::to_rgba8(background);
        const CHUNK: usize = 1 << 14;
        rayon::join(
            || self.color.par_chunks_mut(CHUNK).for_each(|c| c.fill(clear)),
            || self.depth.par_chunks_mut(CHUNK).for_each(|d| d.fill(1.0)),
        );
    }

    /// Makes this a `width × height` target cleared to `background`: in
    /// place when it has that size already, else a new one.
    pub fn reset(&mut self, width: u32, height: u32, background: Vec4) {
        if (self.width, self.height) == (width, height) {
            self.clear(background);
        } else {
            *self = Target::new(width, height, background);
        }
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The colour buffer as RGBA8 bytes, top row first.
    pub fn rgba8(&self) -> &[u8] {
        self.color.as_flattened()
    }

    /// The colour of pixel (x, y), y counted from the top.
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        self.color[y as usize * self.width as usize + x as usize]
    }

    /// The depth at pixel (x, y), y counted from the top.
    pub fn depth(&self, x: u32, y: u32) -> f32 {
        self.depth[y as usize * self.width as usize + x as usize]
    }

    pub(crate) fn buffers_mut(&mut self) -> (&mut [[u8; 4]], &mut [f32]) {
        (&mut self.color, &mut self.depth)
    }

    /// Averages each `factor × factor` block into one pixel (the resolve of
    /// ordered-grid supersampling, [`resolve_rgba8`]); the depth keeps each
    /// block's nearest.
    ///
    /// # Panics
    /// If the size is not a multiple of `factor`.
    pub fn downsample(&self, factor: u32) -> Target {
        if factor == 1 {
            return self.clone();
        }
        let rgba = resolve_rgba8(self.rgba8(), self.width, self.height, factor);
        let (w, h) = (self.width / factor, self.height / factor);
        let color = rgba.chunks_exact(4).map(|p| [p[0], p[1], p[2], p[3]]).collect();
        let mut depth = Vec::with_capacity(w as usize * h as usize);
        for y in 0..h {
            for x in 0..w {
                let block = (0..factor).flat_map(|sy| (0..factor).map(move |sx| (sx, sy)));
                let nearest = block.fold(1.0f32, |d, (sx, sy)| {
                    d.min(self.depth[((y * factor + sy) * self.width + x * factor + sx) as usize])
                });
                depth.push(nearest);
            }
        }
        Target { width: w, height: h, color, depth }
    }

    /// Every pixel's alpha set to 1 (255): the image as a window shows it
    /// (glman's window, like any default framebuffer on screen, shows no
    /// transparency).
    pub fn opaque(mut self) -> Target {
        self.color.iter_mut().for_each(|c| c[3] = 255);
        self
    }

    /// Writes the colour buffer as a PNG, atomically: into a temporary file
    /// beside `path`, then renamed over it, so a crash never leaves a
    /// half-written image.
    pub fn write_png(&self, path: &Path) -> Result<(), crate::RasterError> {
        write_png_atomic(path, self.rgba8(), self.width, self.height)
    }
}

/// The resolve of ordered-grid supersampling: each `factor × factor` block
/// of a `width × height` RGBA8 image averaged into one pixel, rounding to
/// nearest. Both renderers resolve with it, so their images agree exactly.
///
/// # Panics
/// If the size is not a multiple of `factor`, or `rgba` is not that size.
pub fn resolve_rgba8(rgba: &[u8], width: u32, height: u32, factor: u32) -> Vec<u8> {
    assert!(
        factor > 0 && width.is_multiple_of(factor) && height.is_multiple_of(factor),
        "size not a multiple of {factor}"
    );
    assert_eq!(rgba.len(), width as usize * height as usize * 4, "not a {width}×{height} RGBA8 image");
    if factor == 1 {
        return rgba.to_vec();
    }
    let (w, h) = (width / factor, height / factor);
    let n = factor * factor;
    let mut out = Vec::with_capacity(w as usize * h as usize * 4);
    for y in 0..h {
        for x in 0..w {
            let mut sum = [0u32; 4];
            for sy in 0..factor {
                for sx in 0..factor {
                    let i = (((y * factor + sy) * width + x * factor + sx) * 4) as usize;
                    for c in 0..4 {
                        sum[c] += u32::from(rgba[i + c]);
                    }
                }
            }
            out.extend(sum.map(|s| ((s + n / 2) / n) as u8));
        }
    }
    out
}

/// Writes RGBA8 pixels as a PNG at `path` atomically (temporary file, then
/// rename). A name with another extension (`out.jpg`) is refused rather
/// than given PNG bytes under a misleading name.
pub fn write_png_atomic(path: &Path, rgba: &[u8], width: u32, height: u32) -> Result<(), crate::RasterError> {
    check_png_name(path)?;
    let mut png = Vec::new();
    image::write_buffer_with_format(
        &mut std::io::Cursor::new(&mut png),
        rgba,
        width,
        height,
        image::ExtendedColorType::Rgba8,
        image::ImageFormat::Png,
    )
    .map_err(|e| crate::RasterError::Write { path: path.to_path_buf(), source: std::io::Error::other(e) })?;
    write_atomic(path, &png)
}

/// Checks, before any work, that `path` may receive a PNG: its extension is
/// `.png` (any case) or it has none (`/dev/stdout`).
pub fn check_png_name(path: &Path) -> Result<(), crate::RasterError> {
    match path.extension().filter(|e| !e.eq_ignore_ascii_case("png")) {
        Some(extension) => {
            let message =
                format!("shadelab writes PNG images: name the file .png, not .{}", extension.to_string_lossy());
            Err(crate::RasterError::Write { path: path.to_path_buf(), source: std::io::Error::other(message) })
        }
        None => Ok(()),
    }
}

/// Writes `bytes` to `path` atomically: into a new temporary file of a
/// unique name beside it (`tempfile`, so two writers never meet), synced,
/// given the mode of the file it replaces, then renamed over it, and the
/// folder synced, so that a crash or an interruption at any moment leaves
/// either the old file or the new one, never a half-written one (the
/// temporary is removed on failure). A new file gets the mode a plain
/// `create` gives it (0666 less the umask).
///
/// A symbolic link is written through (the file it names is replaced, the
/// link stays). A path that is not a regular file (a device such as
/// `/dev/stdout`, a pipe) is written to directly, as it cannot be replaced;
/// a folder is an error.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), crate::RasterError> {
    use std::io::Write as _;
    let error = |source: std::io::Error| crate::RasterError::Write { path: path.to_path_buf(), source };
    let target = link_target(path).map_err(error)?;
    let replaced = match std::fs::metadata(&target) {
        Ok(m) if m.is_dir() => return Err(error(std::io::Error::other("it is a folder"))),
        Ok(m) if !m.is_file() => {
            let mut file = std::fs::OpenOptions::new().write(true).open(&target).map_err(error)?;
            return file.write_all(bytes).and_then(|()| file.flush()).map_err(error);
        }
        Ok(m) => Some(m.permissions()),
        Err(_) => None,
    };
    let dir = target.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let name = target.file_name().ok_or_else(|| error(std::io::Error::other("not a file name")))?;
    let prefix = format!(".{}.", name.to_string_lossy());
    let mut builder = tempfile::Builder::new();
    builder.prefix(&prefix).suffix(".tmp");
    // tempfile's own default is 0600; ask for what the file would get.
    #[cfg(unix)]
    builder.permissions(replaced.clone().unwrap_or_else(|| std::os::unix::fs::PermissionsExt::from_mode(0o666)));
    let mut temporary = builder.tempfile_in(dir).map_err(error)?;
    temporary.write_all(bytes).and_then(|()| temporary.as_file().sync_all()).map_err(error)?;
    if let Some(permissions) = replaced {
        // The requested mode was narrowed by the umask: give the exact one.
        temporary.as_file().set_permissions(permissions).map_err(error)?;
    }
    temporary.persist(&target).map_err(|e| error(e.error))?;
    sync_folder(dir).map_err(error)
}

/// Makes a rename in `dir` durable (POSIX: the folder entry is data of the
/// folder). Elsewhere the rename is already durable when it returns.
fn sync_folder(dir: &Path) -> std::io::Result<()> {
    #[cfg(unix)]
    {
        std::fs::File::open(dir)?.sync_all()
    }
    #[cfg(not(unix))]
    {
        let _ = dir;
        Ok(())
    }
}

/// The file `path` names after following symbolic links (which need not
/// exist yet); `path` itself when it is no link.
fn link_target(path: &Path) -> std::io::Result<std::path::PathBuf> {
    let mut target = path.to_path_buf();
    for _ in 0..40 {
        match std::fs::symlink_metadata(&target) {
            Ok(m) if m.file_type().is_symlink() => {
                let link = std::fs::read_link(&target)?;
                target = match target.parent() {
                    Some(dir) if link.is_relative() => dir.join(link),
                    _ => link,
                };
            }
            _ => return Ok(target),
        }
    }
    Err(std::io::Error::other("too many levels of symbolic links"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn from_rgba8_keeps_the_pixels_and_clears_depth() {
        let target = Target::from_rgba8(2, 1, vec![1, 2, 3, 4, 5, 6, 7, 8]);
        assert_eq!((target.pixel(0, 0), target.pixel(1, 0)), ([1, 2, 3, 4], [5, 6, 7, 8]));
        assert_eq!((target.depth(0, 0), target.depth(1, 0)), (1.0, 1.0));
    }

    #[test]
    #[should_panic(expected = "pixel count")]
    fn from_rgba8_refuses_a_wrong_length() {
        Target::from_rgba8(2, 2, vec![0; 12]);
    }

    #[test]
    fn downsample_resolves_rgba8_pixels() {
        let mut rgba = Vec::new();
        for i in 0..16u32 {
            rgba.extend([(i * 17) as u8, (255 - i * 3) as u8, (i % 3) as u8 * 100, 255]);
        }
        let target = Target::from_rgba8(4, 4, rgba);
        let small = target.downsample(2);
        assert_eq!((small.width(), small.height()), (2, 2));
        // Top-left block: pixels 0, 1, 4, 5 → red (0 + 17 + 68 + 85) / 4 = 42.5 → 43.
        assert_eq!(small.pixel(0, 0)[0], 43);
        assert_eq!(target.downsample(1), target);
    }
}
