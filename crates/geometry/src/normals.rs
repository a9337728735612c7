//! Computed vertex normals and tangents, for meshes that do not come with them
//! (OBJ files without `vn`, or with `vt` but no tangents).
//!
//! Normals are smooth and area-weighted: each face contributes its
//! unnormalised cross product, whose length is twice its area, so a sliver
//! does not count as much as a big face. Faces are gathered around a
//! *position*, not around a vertex index: an OBJ vertex that is split only
//! because its texture coordinates differ across a seam still gets one smooth
//! normal. With a crease angle each corner averages only the faces around its
//! position whose normals are within the angle of its own face's, and a
//! vertex whose corners end up with different normals is split, so hard
//! edges stay hard. Where more than [`EXACT_GROUP_LIMIT`] faces meet at one
//! position the faces are first grouped greedily by direction (at most
//! [`MAX_CLUSTERS`] groups), which keeps the work linear on hostile input such
//! as a fan of a million triangles; ordinary meshes never get near it.
//!
//! Tangents follow the texture's s direction (∂P/∂s, solved per triangle from
//! the position and texture-coordinate differences), accumulated weighted by
//! area and made perpendicular to the normal. Where the texture coordinates
//! define no direction (degenerate or missing mapping) any unit vector
//! perpendicular to the normal is used, so tangents are always valid.

use std::collections::HashMap;

use glam::Vec3;

use crate::mesh::Mesh;

/// Positions with more incident faces than this use greedy clustering.
const EXACT_GROUP_LIMIT: usize = 64;

/// The most direction clusters at one position.
const MAX_CLUSTERS: usize = 32;

impl Mesh {
    /// The unit geometric normal of triangle `triangle` (from its winding), or
    /// zero for a degenerate triangle or an index out of range.
    pub fn face_normal(&self, triangle: usize) -> Vec3 {
        self.indices
            .get(3 * triangle..3 * triangle + 3)
            .and_then(|t| {
                let p = |i: u32| self.positions.get(i as usize).copied();
                Some(face_cross(p(t[0])?, p(t[1])?, p(t[2])?).normalize_or_zero())
            })
            .unwrap_or(Vec3::ZERO)
    }

    /// Replaces the normals with smooth, area-weighted ones.
    ///
    /// With `crease_angle_degrees` = `None` every face around a position
    /// counts, and the vertex list is unchanged. With `Some(angle)` faces that
    /// meet at more than `angle` (clamped to 0–180) keep separate normals:
    /// vertices are split where needed (unreferenced vertices are dropped
    /// then). Tangents are cleared (recompute them with
    /// [`Mesh::compute_tangents_from_uv`]). A vertex with no usable face
    /// gets +Z.
    pub fn compute_normals(&mut self, crease_angle_degrees: Option<f32>) {
        let n = self.vertex_count();
        let corners = self.triangle_count() * 3;
        if self.indices.iter().any(|&i| i as usize >= n) {
            // Inconsistent mesh: give every vertex a valid normal and stop.
            self.normals = vec![Vec3::Z; n];
            return;
        }
        let faces: Vec<Vec3> = self
            .triangles()
            .map(|[a, b, c]| {
                let p = |i: u32| self.positions[i as usize];
                face_cross(p(a), p(b), p(c))
            })
            .collect();

        // Group vertices by position, then list each group's corners (CSR).
        let mut group_of_position: HashMap<[u32; 3], u32> = HashMap::new();
        let group: Vec<u32> = self
            .positions
            .iter()
            .map(|p| {
                let next = group_of_position.len() as u32;
                *group_of_position.entry(position_key(*p)).or_insert(next)
            })
            .collect();
        let groups = group_of_position.len();
        drop(group_of_position);
        let mut start = vec![0usize; groups + 1];
        for &v in &self.indices[..corners] {
            start[group[v as usize] as usize + 1] += 1;
        }
        for g in 0..groups {
            start[g + 1] += start[g];
        }
        let mut fill = start.clone();
        let mut members = vec![0u32; corners];
        for (c, &v) in self.indices[..corners].iter().enumerate() {
            let g = group[v as usize] as usize;
            members[fill[g]] = c as u32;
            fill[g] += 1;
        }

        let cos_limit = crease_angle_degrees.map(|a| {
            let a = if a.is_nan() { 180.0 } else { a.clamp(0.0, 180.0) };
            a.to_radians().cos()
        });
        let mut corner_normal = vec![Vec3::ZERO; corners];
        for g in 0..groups {
            let group_corners = &members[start[g]..start[g + 1]];
            group_normals(group_corners, &faces, cos_limit, &mut corner_normal);
        }

        match cos_limit {
            None => {
                let mut normals = vec![Vec3::Z; n];
                for (c, &v) in self.indices[..corners].iter().enumerate() {
                    normals[v as usize] = corner_normal[c];
                }
                self.normals = normals;
                self.tangents = None;
            }
            Some(_) => self.split_by_corner_normals(&corner_normal),
        }
    }

    /// Rebuilds the vertex list so that each corner gets its own normal,
    /// sharing vertices whose index and normal agree.
    fn split_by_corner_normals(&mut self, corner_normal: &[Vec3]) {
        let mut map: HashMap<(u32, [u32; 3]), u32> = HashMap::new();
        let mut out =
            Mesh { colors: self.colors.as_ref().map(|_| Vec::new()), surface: self.surface, ..Mesh::default() };
        let has_patches = !self.patches.is_empty();
        for (c, &v) in self.indices.iter().enumerate() {
            let normal = corner_normal[c];
            let key = (v, normal.to_array().map(f32::to_bits));
            let index = *map.entry(key).or_insert_with(|| {
                let vi = v as usize;
                out.positions.push(self.positions[vi]);
                out.normals.push(normal);
                out.tex_coords.push(self.tex_coords.get(vi).copied().unwrap_or_default());
                if let (Some(dst), Some(src)) = (out.colors.as_mut(), self.colors.as_ref()) {
                    dst.push(src.get(vi).copied().unwrap_or(glam::Vec4::ONE));
                }
                if has_patches {
                    out.patches.push(self.patches.get(vi).copied().unwrap_or(0));
                }
                (out.positions.len() - 1) as u32
            });
            out.indices.push(index);
        }
        *self = out;
    }

    /// Replaces the tangents with ones along the texture's s direction,
    /// perpendicular to the normals (see the module documentation). Needs one
    /// normal and one texture coordinate per vertex; otherwise it does
    /// nothing.
    pub fn compute_tangents_from_uv(&mut self) {
        let n = self.vertex_count();
        if self.normals.len() != n || self.tex_coords.len() != n || self.indices.iter().any(|&i| i as usize >= n) {
            return;
        }
        let mut acc = vec![Vec3::ZERO; n];
        for [a, b, c] in self.triangles() {
            let (a, b, c) = (a as usize, b as usize, c as usize);
            let e1 = self.positions[b] - self.positions[a];
            let e2 = self.positions[c] - self.positions[a];
            let d1 = self.tex_coords[b] - self.tex_coords[a];
            let d2 = self.tex_coords[c] - self.tex_coords[a];
            let det = d1.x * d2.y - d2.x * d1.y;
            if det == 0.0 || !det.is_finite() {
                continue;
            }
            let ds = ((e1 * d2.y - e2 * d1.y) / det).normalize_or_zero();
            let area = e1.cross(e2).length();
            if !area.is_finite() {
                continue;
            }
            for v in [a, b, c] {
                acc[v] += ds * area;
            }
        }
        let tangents = acc
            .iter()
            .zip(&self.normals)
            .map(|(&t, &normal)| {
                let t = (t - normal * normal.dot(t)).normalize_or_zero();
                if t == Vec3::ZERO { any_perpendicular(normal) } else { t }
            })
            .collect();
        self.tangents = Some(tangents);
    }
}

/// A unit vector perpendicular to `n` (any one; `n` need not be unit).
pub(crate) fn any_perpendicular(n: Vec3) -> Vec3 {
    // Pixar's branchless orthonormal basis (Duff et al. 2017), on a unit `n`.
    let n = n.normalize_or(Vec3::Z);
    let sign = 1.0f32.copysign(n.z);
    let a = -1.0 / (sign + n.z);
    let b = n.x * n.y * a;
    Vec3::new(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x).normalize_or(Vec3::X)
}

/// Twice the triangle's area times its unit normal (counter-clockwise).
fn face_cross(a: Vec3, b: Vec3, c: Vec3) -> Vec3 {
    (b - a).cross(c - a)
}

/// A hashable position; −0 and +0 are the same position.
fn position_key(p: Vec3) -> [u32; 3] {
    (p + Vec3::ZERO).to_array().map(f32::to_bits)
}

/// Computes the normal of every corner in one position group.
fn group_normals(group_corners: &[u32], faces: &[Vec3], cos_limit: Option<f32>, corner_normal: &mut [Vec3]) {
    let face_of = |c: u32| faces[c as usize / 3];
    let finish = |sum: Vec3, own: Vec3| {
        let n = sum.normalize_or_zero();
        if n != Vec3::ZERO {
            n
        } else {
            let own = own.normalize_or_zero();
            if own != Vec3::ZERO { own } else { Vec3::Z }
        }
    };
    match cos_limit {
        None => {
            let sum = group_corners.iter().fold(Vec3::ZERO, |s, &c| s + finite_or_zero(face_of(c)));
            for &c in group_corners {
                corner_normal[c as usize] = finish(sum, face_of(c));
            }
        }
        Some(cos_limit) if group_corners.len() <= EXACT_GROUP_LIMIT => {
            for &c in group_corners {
                let own = face_of(c).normalize_or_zero();
                let sum = group_corners.iter().fold(Vec3::ZERO, |s, &other| {
                    let f = finite_or_zero(face_of(other));
                    let fu = f.normalize_or_zero();
                    if own == Vec3::ZERO || fu == Vec3::ZERO || fu.dot(own) >= cos_limit { s + f } else { s }
                });
                corner_normal[c as usize] = finish(sum, own);
            }
        }
        Some(cos_limit) => {
            // Greedy clusters: (representative direction, area-weighted sum).
            let mut clusters: Vec<(Vec3, Vec3)> = Vec::new();
            let mut cluster_of = Vec::with_capacity(group_corners.len());
            for &c in group_corners {
                let f = finite_or_zero(face_of(c));
                let fu = f.normalize_or_zero();
                let found = clusters.iter().position(|(rep, _)| fu == Vec3::ZERO || rep.dot(fu) >= cos_limit);
                let k = match found {
                    Some(k) => k,
                    None if clusters.len() < MAX_CLUSTERS => {
                        clusters.push((fu, Vec3::ZERO));
                        clusters.len() - 1
                    }
                    None => {
                        let dots = clusters.iter().map(|(rep, _)| rep.dot(fu));
                        dots.enumerate().max_by(|a, b| a.1.total_cmp(&b.1)).map_or(0, |(k, _)| k)
                    }
                };
                clusters[k].1 += f;
                cluster_of.push(k);
            }
            for (&c, &k) in group_corners.iter().zip(&cluster_of) {
                corner_normal[c as usize] = finish(clusters[k].1, face_of(c));
            }
        }
    }
}

fn finite_or_zero(v: Vec3) -> Vec3 {
    if v.is_finite() { v } else { Vec3::ZERO }
}

#[cfg(test)]
mod tests {
    use glam::Vec2;

    use super::*;

    /// Two triangles folded along the x axis at `fold_degrees`, sharing
    /// positions but not vertices.
    fn hinge(fold_degrees: f32) -> Mesh {
        let a = fold_degrees.to_radians();
        let positions = vec![Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::ZERO, Vec3::new(0.0, -a.cos(), a.sin()), Vec3::X];
        let n = positions.len();
        Mesh {
            positions,
            normals: vec![Vec3::Z; n],
            tex_coords: vec![Vec2::ZERO; n],
            indices: vec![0, 1, 2, 3, 4, 5],
            ..Mesh::default()
        }
    }

    #[test]
    fn flat_faces_get_their_face_normal() {
        let mut m = hinge(0.0);
        m.compute_normals(None);
        for n in &m.normals {
            assert!((*n - Vec3::Z).length() < 1e-6, "{n}");
        }
    }

    #[test]
    fn smooth_normals_average_across_shared_positions() {
        let mut m = hinge(90.0);
        m.compute_normals(None);
        // Shared positions (0 and X) get the mean of +Z and the other face's
        // normal; the unshared corners keep their face's.
        let other = m.face_normal(1);
        let mean = (Vec3::Z + other).normalize();
        assert!((m.normals[0] - mean).length() < 1e-6);
        assert!((m.normals[1] - mean).length() < 1e-6);
        assert!((m.normals[2] - Vec3::Z).length() < 1e-6);
        assert_eq!(m.vertex_count(), 6);
    }

    #[test]
    fn a_crease_keeps_sharp_edges_sharp_and_smooths_gentle_ones() {
        let mut sharp = hinge(90.0);
        sharp.compute_normals(Some(30.0));
        let fa = sharp.face_normal(0);
        let fb = sharp.face_normal(1);
        for t in 0..2 {
            let f = if t == 0 { fa } else { fb };
            for k in 0..3 {
                let n = sharp.normals[sharp.indices[3 * t + k] as usize];
                assert!((n - f).length() < 1e-6, "corner {t}.{k}: {n} vs {f}");
            }
        }
        let mut gentle = hinge(20.0);
        gentle.compute_normals(Some(30.0));
        let mean = (gentle.face_normal(0) + gentle.face_normal(1)).normalize();
        let shared = gentle.normals[gentle.indices[0] as usize];
        assert!((shared - mean).length() < 1e-6);
    }

    #[test]
    fn a_crease_splits_a_shared_vertex() {
        // A cube corner: three faces meeting at right angles share vertex 0.
        let positions = vec![Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::Z];
        let mut m = Mesh {
            normals: vec![Vec3::Z; 4],
            tex_coords: vec![Vec2::ZERO; 4],
            positions,
            indices: vec![0, 2, 1, 0, 1, 3, 0, 3, 2],
            ..Mesh::default()
        };
        m.compute_normals(Some(45.0));
        // Vertex 0 split into 3, and vertices 1, 2, 3 each into 2.
        assert_eq!(m.vertex_count(), 9);
        m.validate().unwrap();
        let mut smooth = m.clone();
        smooth.compute_normals(None);
        assert_eq!(smooth.vertex_count(), 9);
    }

    #[test]
    fn a_huge_fan_is_clustered_not_quadratic() {
        let spokes = 100_000u32;
        let mut positions = vec![Vec3::ZERO];
        for i in 0..=spokes {
            let a = i as f32 / spokes as f32 * std::f32::consts::TAU;
            positions.push(Vec3::new(a.cos(), a.sin(), 0.0));
        }
        let indices = (0..spokes).flat_map(|i| [0, i + 1, i + 2]).collect();
        let n = positions.len();
        let mut m =
            Mesh { positions, normals: vec![Vec3::Z; n], tex_coords: vec![Vec2::ZERO; n], indices, ..Mesh::default() };
        m.compute_normals(Some(10.0));
        assert!(m.normals.iter().all(|n| (*n - Vec3::Z).length() < 1e-5));
    }

    #[test]
    fn tangents_follow_the_s_direction() {
        let mut m = Mesh {
            positions: vec![Vec3::ZERO, Vec3::Y, Vec3::new(0.0, 1.0, 1.0)],
            normals: vec![Vec3::X; 3],
            tex_coords: vec![Vec2::ZERO, Vec2::X, Vec2::ONE],
            indices: vec![0, 1, 2],
            ..Mesh::default()
        };
        m.compute_tangents_from_uv();
        for t in m.tangents.as_ref().unwrap() {
            assert!((*t - Vec3::Y).length() < 1e-6, "{t}");
        }
        // Degenerate mapping: still unit and perpendicular.
        m.tex_coords = vec![Vec2::ZERO; 3];
        m.compute_tangents_from_uv();
        m.validate().unwrap();
    }
}
