//! ESRI shapefiles (`.shp`), for glman's `Shp file.shp`: the shapes' outlines
//! as line segments, at the file's own coordinates with z = 0.
//!
//! The format (ESRI Shapefile Technical Description, 1998): a 100-byte
//! header — file code 9994 and the file's length in 16-bit words, both
//! big-endian; version 1000 and the shape type, little-endian, and the
//! bounding box — then records, each an 8-byte big-endian header (record
//! number, content length in 16-bit words) and its content, little-endian:
//! the shape type, then for a polyline (3) or polygon (5) the bounding box,
//! the part count, the point count, each part's first point and the points
//! (x, y as doubles). Their Z (13, 15) and M (23, 25) variants carry more
//! after the points, which the content length skips. Points (1, 11, 21) and
//! multipoints (8, 18, 28) become [`Mesh::points`]; null shapes (0) draw
//! nothing.
//!
//! Each part of a polyline is a line strip and each ring of a polygon a
//! closed one (its last point repeats the first); the mesh lists their
//! segments as [`Mesh::lines`]. Coordinates are kept as the file has them
//! (state-plane feet run to millions): the course's shader recentres and
//! rescales them with uniforms.

use glam::{Vec2, Vec3};

use crate::error::GeometryError;
use crate::mesh::Mesh;

/// The most points a shapefile may bring (about what 20 million triangles cost).
pub const MAX_SHP_POINTS: usize = 20_000_000;

/// Reads the shapefile at `path` of `files` ([`parse_shp`]).
pub fn load_shp(files: &dyn shadelab_files::FileSource, path: &std::path::Path) -> Result<Mesh, GeometryError> {
    let file = path.display().to_string();
    let bytes = files.read(path).map_err(|source| GeometryError::Io { file: file.clone(), source })?;
    parse_shp(&bytes).map_err(|reason| GeometryError::Shapefile { file, reason })
}

/// The shapes of a shapefile's bytes as line segments and points, or what
/// is wrong with them (with the byte offset where it is).
pub fn parse_shp(bytes: &[u8]) -> Result<Mesh, String> {
    if bytes.len() < 100 || be_i32(bytes, 0) != Some(9994) {
        return Err("not an ESRI shapefile (it does not start with the file code 9994)".to_string());
    }
    let mut mesh = Mesh::with_capacity(0, 0);
    let mut at = 100;
    while at + 8 <= bytes.len() {
        let words = be_i32(bytes, at + 4).unwrap_or(-1);
        let end = usize::try_from(words).ok().and_then(|w| (at + 8).checked_add(2 * w));
        let Some(end) = end.filter(|&e| e <= bytes.len()) else {
            return Err(format!("the record at byte {at} runs past the end of the file (truncated?)"));
        };
        record(&bytes[at + 8..end], &mut mesh).map_err(|e| format!("the record at byte {at}: {e}"))?;
        if mesh.positions.len() > MAX_SHP_POINTS {
            return Err(format!("more than {MAX_SHP_POINTS} points"));
        }
        at = end;
    }
    Ok(mesh)
}

/// Appends one record's shape to `mesh`.
fn record(content: &[u8], mesh: &mut Mesh) -> Result<(), String> {
    let Some(kind) = le_i32(content, 0) else { return Ok(()) };
    match kind {
        0 => Ok(()),
        1 | 11 | 21 => {
            let p = point(content, 4).ok_or("the point is cut short")?;
            let i = push(mesh, p);
            mesh.points.push(i);
            Ok(())
        }
        8 | 18 | 28 => {
            let count = count(content, 36)?;
            for k in 0..count {
                let p = point(content, 40 + 16 * k).ok_or("its points are cut short")?;
                let i = push(mesh, p);
                mesh.points.push(i);
            }
            Ok(())
        }
        3 | 13 | 23 | 5 | 15 | 25 => polyline(content, mesh),
        other => Err(format!("shape type {other} is not one shadelab draws (points, polylines, polygons)")),
    }
}

/// A polyline's or polygon's parts, each a strip of segments.
fn polyline(content: &[u8], mesh: &mut Mesh) -> Result<(), String> {
    let (parts, points) = (count(content, 36)?, count(content, 40)?);
    let starts: Vec<usize> = (0..parts)
        .map(|k| le_i32(content, 44 + 4 * k).and_then(|s| usize::try_from(s).ok()).ok_or("its parts are cut short"))
        .collect::<Result<_, _>>()?;
    let first = 44 + 4 * parts;
    let base = mesh.positions.len() as u32;
    for k in 0..points {
        let p = point(content, first + 16 * k).ok_or("its points are cut short")?;
        push(mesh, p);
    }
    for (k, &start) in starts.iter().enumerate() {
        let end = starts.get(k + 1).copied().unwrap_or(points);
        if start > end || end > points {
            return Err(format!("part {k} runs from point {start} to {end} of {points}"));
        }
        for i in start..end.saturating_sub(1) {
            mesh.lines.extend([base + i as u32, base + i as u32 + 1]);
        }
    }
    Ok(())
}

/// Appends a vertex at `p` (z = 0), facing +Z.
fn push(mesh: &mut Mesh, p: Vec2) -> u32 {
    mesh.push_vertex(p.extend(0.0), Vec3::Z, Vec3::X, Vec2::ZERO)
}

/// The count at `at`, checked against what the content can hold.
fn count(content: &[u8], at: usize) -> Result<usize, String> {
    let n = le_i32(content, at).ok_or("it is cut short")?;
    usize::try_from(n).ok().filter(|&n| n <= content.len() / 4).ok_or_else(|| format!("a count of {n}"))
}

fn point(content: &[u8], at: usize) -> Option<Vec2> {
    let x = f64::from_le_bytes(content.get(at..at + 8)?.try_into().ok()?);
    let y = f64::from_le_bytes(content.get(at + 8..at + 16)?.try_into().ok()?);
    (x.is_finite() && y.is_finite()).then(|| Vec2::new(x as f32, y as f32))
}

fn be_i32(bytes: &[u8], at: usize) -> Option<i32> {
    Some(i32::from_be_bytes(bytes.get(at..at + 4)?.try_into().ok()?))
}

fn le_i32(bytes: &[u8], at: usize) -> Option<i32> {
    Some(i32::from_le_bytes(bytes.get(at..at + 4)?.try_into().ok()?))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A shapefile of `records` (each its content), with a valid header.
    fn file(records: &[Vec<u8>]) -> Vec<u8> {
        let mut b = vec![0u8; 100];
        b[..4].copy_from_slice(&9994i32.to_be_bytes());
        b[28..32].copy_from_slice(&1000i32.to_le_bytes());
        for (n, content) in records.iter().enumerate() {
            b.extend((n as i32 + 1).to_be_bytes());
            b.extend((content.len() as i32 / 2).to_be_bytes());
            b.extend(content);
        }
        let words = (b.len() / 2) as i32;
        b[24..28].copy_from_slice(&words.to_be_bytes());
        b
    }

    /// A polyline (type 3) or polygon (5) record of `parts` over `points`.
    fn poly(kind: i32, parts: &[i32], points: &[(f64, f64)]) -> Vec<u8> {
        let mut c = kind.to_le_bytes().to_vec();
        c.extend([0u8; 32]);
        c.extend((parts.len() as i32).to_le_bytes());
        c.extend((points.len() as i32).to_le_bytes());
        parts.iter().for_each(|p| c.extend(p.to_le_bytes()));
        points.iter().for_each(|(x, y)| c.extend(x.to_le_bytes().iter().chain(&y.to_le_bytes())));
        c
    }

    #[test]
    fn a_polyline_and_a_polygon_become_segments_at_their_coordinates() {
        let square = [(0.0, 0.0), (2.0, 0.0), (2.0, 2.0), (0.0, 2.0), (0.0, 0.0)];
        let bytes = file(&[
            poly(3, &[0, 2], &[(1270000.5, 250000.25), (1270010.5, 250000.25), (5.0, 5.0), (6.0, 6.0), (7.0, 5.0)]),
            poly(5, &[0], &square),
            vec![0, 0, 0, 0], // a null shape
        ]);
        let mesh = parse_shp(&bytes).unwrap();
        mesh.validate().unwrap();
        assert_eq!(mesh.positions.len(), 10);
        assert_eq!(mesh.positions[0], Vec3::new(1270000.5, 250000.25, 0.0));
        // Part 1: one segment; part 2: two; the square's ring: four.
        assert_eq!(mesh.lines, [0, 1, 2, 3, 3, 4, 5, 6, 6, 7, 7, 8, 8, 9]);
        assert_eq!(mesh.triangle_count(), 0);
    }

    #[test]
    fn a_bad_file_says_what_is_wrong() {
        assert!(parse_shp(b"hello").unwrap_err().contains("not an ESRI shapefile"));
        let mut cut = file(&[poly(3, &[0], &[(0.0, 0.0), (1.0, 1.0)])]);
        cut.truncate(cut.len() - 4);
        assert!(parse_shp(&cut).unwrap_err().contains("runs past the end of the file"), "{:?}", parse_shp(&cut));
        let wrong = file(&[poly(3, &[0, 5], &[(0.0, 0.0), (1.0, 1.0)])]);
        assert!(parse_shp(&wrong).unwrap_err().contains("part 0 runs from point 0 to 5 of 2"));
        let patch = file(&[31i32.to_le_bytes().to_vec()]);
        assert!(parse_shp(&patch).unwrap_err().contains("shape type 31"));
    }
}
