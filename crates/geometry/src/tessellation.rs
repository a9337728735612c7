//! OpenGL's fixed-function tessellator (OpenGL 4.0 §2.12.2, "Tessellation
//! Primitive Generation"): a patch's tessellation levels in, the domain
//! coordinates it generates and the primitives that join them out, for the
//! `triangles`, `quads` and `isolines` domains with `equal_spacing`,
//! `fractional_even_spacing` and `fractional_odd_spacing`, `cw`/`ccw` and
//! `point_mode`.
//!
//! # What the spec fixes, and what shadelab chooses
//!
//! The spec fixes how levels are clamped and rounded, how many segments
//! each edge and each inner ring gets, and where the vertices lie for
//! equal spacing; so it fixes every vertex and the number of triangles.
//! It leaves open where the two short segments of a fractional edge go
//! ("placed symmetrically on opposite sides of the subdivided edge") and
//! how the band between two rings is cut into triangles. shadelab puts the
//! short segments at the two ends of the edge, and cuts each side of a band
//! by advancing along whichever side's next point comes first (by its
//! position along the side): every band of a and b segments becomes a + b
//! triangles, as any triangulation of it must.
//!
//! Inner rings are built as the spec builds them: each corner of ring k is
//! where the perpendiculars through the k-th subdivision points of the two
//! edges at that corner meet. In barycentric coordinates (triangles), for a
//! subdivision point at fraction t from the corner, that is
//! `(1 − 4t/3, 2t/3, 2t/3)` about the corner; in (u, v) (quads), `(t_u, t_v)`.

/// A domain's vertices and how they are joined.
#[derive(Debug, Clone, PartialEq)]
pub struct Tessellation {
    /// Domain coordinates (`gl_TessCoord`): (u, v, w) with u + v + w = 1 for
    /// triangles; (u, v, 0) for quads and isolines.
    pub coords: Vec<[f32; 3]>,
    /// Indices into `coords`: triples (triangles), pairs (isolines) or
    /// single vertices (`point_mode`), per [`Tessellation::primitive`].
    pub indices: Vec<u32>,
    /// What the indices make.
    pub primitive: TessPrimitive,
}

/// What a tessellation emits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TessPrimitive {
    /// Triples.
    Triangles,
    /// Pairs (isolines).
    Lines,
    /// Single vertices (`point_mode`).
    Points,
}

/// The abstract patch the evaluation shader's `layout(…) in` names.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Domain {
    /// `triangles`: barycentric (u, v, w).
    Triangles,
    /// `quads`: (u, v) in the unit square.
    Quads,
    /// `isolines`: lines of constant v.
    Isolines,
}

/// How a level is turned into segments.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Spacing {
    /// `equal_spacing`: `ceil(level)` equal segments.
    Equal,
    /// `fractional_even_spacing`: an even count, two shorter segments.
    FractionalEven,
    /// `fractional_odd_spacing`: an odd count, two shorter segments.
    FractionalOdd,
}

/// The largest tessellation level (`GL_MAX_TESS_GEN_LEVEL`, OpenGL's minimum).
pub const MAX_LEVEL: f32 = 64.0;

/// The options of an evaluation shader's `layout(…) in`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct TessLayout {
    /// The domain.
    pub domain: Domain,
    /// The spacing.
    pub spacing: Spacing,
    /// `cw`: triangles wound clockwise (`ccw`, the default: counter-clockwise).
    pub clockwise: bool,
    /// `point_mode`: the vertices as points.
    pub point_mode: bool,
}

impl Domain {
    /// The layout qualifier's word.
    pub fn name(self) -> &'static str {
        match self {
            Domain::Triangles => "triangles",
            Domain::Quads => "quads",
            Domain::Isolines => "isolines",
        }
    }
}

impl Spacing {
    /// The layout qualifier's word.
    pub fn name(self) -> &'static str {
        match self {
            Spacing::Equal => "equal_spacing",
            Spacing::FractionalEven => "fractional_even_spacing",
            Spacing::FractionalOdd => "fractional_odd_spacing",
        }
    }

    /// The clamped level and its segment count (§2.12.2).
    fn round(self, level: f32) -> (f32, u32) {
        match self {
            Spacing::Equal => {
                let f = level.clamp(1.0, MAX_LEVEL);
                (f, f.ceil() as u32)
            }
            Spacing::FractionalEven => {
                let f = level.clamp(2.0, MAX_LEVEL);
                let n = f.ceil() as u32;
                (f, n + n % 2)
            }
            Spacing::FractionalOdd => {
                let f = level.clamp(1.0, MAX_LEVEL - 1.0);
                let n = f.ceil() as u32;
                (f, n + (1 - n % 2))
            }
        }
    }

    /// The positions, from 0 to 1, that cut an edge of level `level` (and,
    /// for an inner ring, `reduced` by 2 per ring): n + 1 of them.
    fn cuts(self, level: f32, reduced: u32) -> Vec<f32> {
        let (f, n) = self.round(level);
        let (f, n) = (f - 2.0 * reduced as f32, n.saturating_sub(2 * reduced));
        segment_cuts(self, f, n)
    }
}

/// The cut positions of an edge of `n` segments from a clamped level `f`:
/// n equal ones, or for fractional spacing n − 2 equal ones with a shorter
/// one at each end, of relative length `(f − (n − 2)) / 2`.
fn segment_cuts(spacing: Spacing, f: f32, n: u32) -> Vec<f32> {
    if n == 0 {
        return vec![0.5];
    }
    let short = match spacing {
        Spacing::Equal => 1.0,
        _ if n <= 2 => 1.0,
        _ => ((f - (n as f32 - 2.0)) / 2.0).clamp(0.0, 1.0),
    };
    let mut lengths = vec![1.0f32; n as usize];
    if short < 1.0 {
        lengths[0] = short;
        lengths[n as usize - 1] = short;
    }
    let total: f32 = lengths.iter().sum();
    let mut cuts = Vec::with_capacity(n as usize + 1);
    let mut at = 0.0;
    cuts.push(0.0);
    for (i, length) in lengths.iter().enumerate() {
        at += length;
        cuts.push(if i + 1 == n as usize { 1.0 } else { at / total });
    }
    cuts
}

/// Whether a patch with these outer levels is discarded: one of the levels
/// the domain uses is zero, negative or NaN (§2.12.2).
fn discarded(outer: &[f32]) -> bool {
    outer.iter().any(|l| l.is_nan() || *l <= 0.0)
}

/// Tessellates one patch with `outer` (4) and `inner` (2) levels.
pub fn tessellate(layout: &TessLayout, outer: [f32; 4], inner: [f32; 2]) -> Tessellation {
    let mut t = match layout.domain {
        Domain::Triangles if discarded(&outer[..3]) => empty(),
        Domain::Quads if discarded(&outer) => empty(),
        Domain::Isolines if discarded(&outer[..2]) => empty(),
        Domain::Triangles => triangles(layout.spacing, outer, inner[0]),
        Domain::Quads => quads(layout.spacing, outer, inner),
        Domain::Isolines => isolines(layout.spacing, outer),
    };
    if layout.clockwise && t.primitive == TessPrimitive::Triangles {
        for triangle in t.indices.chunks_exact_mut(3) {
            triangle.swap(1, 2);
        }
    }
    if layout.point_mode {
        t.indices = (0..t.coords.len() as u32).collect();
        t.primitive = TessPrimitive::Points;
    }
    t
}

fn empty() -> Tessellation {
    Tessellation { coords: Vec::new(), indices: Vec::new(), primitive: TessPrimitive::Triangles }
}

/// Builds the vertices and triangles of a domain from its rings.
struct Builder {
    coords: Vec<[f32; 3]>,
    indices: Vec<u32>,
}

impl Builder {
    fn vertex(&mut self, c: [f32; 3]) -> u32 {
        self.coords.push(c);
        self.coords.len() as u32 - 1
    }

    /// Triangles between an outer polyline and an inner one (both from the
    /// same side's start to its end, each with its points' positions along
    /// the side, 0 to 1), wound counter-clockwise when the inner lies to
    /// the left of the outer's direction.
    fn band(&mut self, outer: &[(u32, f32)], inner: &[(u32, f32)]) {
        let (mut i, mut j) = (0, 0);
        while i + 1 < outer.len() || j + 1 < inner.len() {
            let advance_outer = j + 1 >= inner.len() || (i + 1 < outer.len() && outer[i + 1].1 <= inner[j + 1].1);
            if advance_outer {
                self.indices.extend([outer[i].0, outer[i + 1].0, inner[j].0]);
                i += 1;
            } else {
                self.indices.extend([outer[i].0, inner[j + 1].0, inner[j].0]);
                j += 1;
            }
        }
    }

    fn finish(self, primitive: TessPrimitive) -> Tessellation {
        Tessellation { coords: self.coords, indices: self.indices, primitive }
    }
}

/// A point `t` of the way from `a` to `b`.
fn lerp(a: [f32; 3], b: [f32; 3], t: f32) -> [f32; 3] {
    [0, 1, 2].map(|k| a[k] + (b[k] - a[k]) * t)
}

/// The inner level as the spec treats it: 1 + ε (two or three segments)
/// when it is 1 but an outer level is more.
fn effective_inner(spacing: Spacing, inner: f32, outer: &[f32]) -> f32 {
    let (_, n) = spacing.round(inner);
    let outer_more = outer.iter().any(|&o| spacing.round(o).1 > 1);
    if n == 1 && outer_more { 1.0 + 1e-3 } else { inner }
}

/// The ring sides of a polygon: for each side (corner i to corner i + 1),
/// its vertices from the corner on, the corner shared with the side before.
fn ring(b: &mut Builder, corners: &[[f32; 3]], cuts: &[Vec<f32>]) -> Vec<Vec<(u32, f32)>> {
    let ids: Vec<u32> = corners.iter().map(|&c| b.vertex(c)).collect();
    let sides = corners.len();
    (0..sides)
        .map(|s| {
            let (a, z) = (corners[s], corners[(s + 1) % sides]);
            let mut side = vec![(ids[s], 0.0)];
            for &t in &cuts[s][1..cuts[s].len() - 1] {
                side.push((b.vertex(lerp(a, z, t)), t));
            }
            side.push((ids[(s + 1) % sides], 1.0));
            side
        })
        .collect()
}

/// The `triangles` domain: rings of triangles toward the centre.
fn triangles(spacing: Spacing, outer: [f32; 4], inner: f32) -> Tessellation {
    let mut b = Builder { coords: Vec::new(), indices: Vec::new() };
    let corners = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let all_one = spacing.round(inner).1 == 1 && outer[..3].iter().all(|&o| spacing.round(o).1 == 1);
    if all_one {
        let ids = corners.map(|c| b.vertex(c));
        b.indices.extend(ids);
        return b.finish(TessPrimitive::Triangles);
    }
    let inner = effective_inner(spacing, inner, &outer[..3]);
    // Side s runs from corner s to corner s + 1: from u to v is the edge
    // w = 0 (outer[2]), v to w is u = 0 (outer[0]), w to u is v = 0 (outer[1]).
    let outer_cuts = [2, 0, 1].map(|l| spacing.cuts(outer[l], 0));
    let mut sides = ring(&mut b, &corners, &outer_cuts);
    let inner_edge = spacing.cuts(inner, 0);
    let n = spacing.round(inner).1;
    for k in 1..=n / 2 {
        let t = inner_edge[k as usize];
        let ring_corners = [0, 1, 2].map(|c| {
            let mut p = [2.0 * t / 3.0; 3];
            p[c] = 1.0 - 4.0 * t / 3.0;
            p
        });
        let segments = n - 2 * k;
        let inner_sides = if segments == 0 {
            let centre = b.vertex([1.0 / 3.0; 3]);
            vec![vec![(centre, 0.0)]; 3]
        } else {
            let cuts = spacing.cuts(inner, k);
            ring(&mut b, &ring_corners, &[cuts.clone(), cuts.clone(), cuts])
        };
        for (outer_side, inner_side) in sides.iter().zip(&inner_sides) {
            b.band(outer_side, inner_side);
        }
        sides = inner_sides;
    }
    if n % 2 == 1 {
        // The innermost ring is one triangle.
        b.indices.extend([sides[0][0].0, sides[1][0].0, sides[2][0].0]);
    }
    b.finish(TessPrimitive::Triangles)
}

/// The `quads` domain: rings of rectangles toward the centre, the
/// innermost a row (or column) of quads, a line, or a point.
fn quads(spacing: Spacing, outer: [f32; 4], inner: [f32; 2]) -> Tessellation {
    let mut b = Builder { coords: Vec::new(), indices: Vec::new() };
    let corners = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]];
    let rounded = |l: f32| spacing.round(l).1;
    if rounded(inner[0]) == 1 && rounded(inner[1]) == 1 && outer.iter().all(|&o| rounded(o) == 1) {
        let ids = corners.map(|c| b.vertex(c));
        b.indices.extend([ids[0], ids[1], ids[2], ids[0], ids[2], ids[3]]);
        return b.finish(TessPrimitive::Triangles);
    }
    let inner = inner.map(|l| effective_inner(spacing, l, &outer));
    // Sides: bottom (v = 0, outer[1]), right (u = 1, outer[2]), top
    // (v = 1, outer[3]), left (u = 0, outer[0]); each from corner s.
    let outer_cuts = [1, 2, 3, 0].map(|l| spacing.cuts(outer[l], 0));
    let mut sides = ring(&mut b, &corners, &outer_cuts);
    let (nu, nv) = (rounded(inner[0]), rounded(inner[1]));
    let (edge_u, edge_v) = (spacing.cuts(inner[0], 0), spacing.cuts(inner[1], 0));
    let rings = nu.min(nv) / 2;
    for k in 1..=rings {
        let (tu, tv) = (edge_u[k as usize], edge_v[k as usize]);
        let ring_corners = [[tu, tv, 0.0], [1.0 - tu, tv, 0.0], [1.0 - tu, 1.0 - tv, 0.0], [tu, 1.0 - tv, 0.0]];
        let (su, sv) = (nu - 2 * k, nv - 2 * k);
        let inner_sides = if su == 0 || sv == 0 {
            collapsed_ring(&mut b, spacing, inner, k, &ring_corners, su == 0)
        } else {
            let cuts_u = spacing.cuts(inner[0], k);
            let cuts_v = spacing.cuts(inner[1], k);
            ring(&mut b, &ring_corners, &[cuts_u.clone(), cuts_v.clone(), reversed(&cuts_u), reversed(&cuts_v)])
        };
        for (outer_side, inner_side) in sides.iter().zip(&inner_sides) {
            b.band(outer_side, inner_side);
        }
        sides = inner_sides;
    }
    if nu.min(nv) % 2 == 1 {
        // The innermost ring is a row of quads: its two long sides face
        // each other, cut alike.
        let (bottom, top) = (&sides[0], &sides[2]);
        let (left, right) = (&sides[3], &sides[1]);
        if bottom.len() >= right.len() {
            let top: Vec<(u32, f32)> = top.iter().rev().map(|&(i, t)| (i, 1.0 - t)).collect();
            b.band(bottom, &top);
        } else {
            let left: Vec<(u32, f32)> = left.iter().rev().map(|&(i, t)| (i, 1.0 - t)).collect();
            b.band(right, &left);
        }
    }
    b.finish(TessPrimitive::Triangles)
}

/// The innermost ring of quads when it has no width (`along_v`: a line up
/// the middle at u = ½) or no height (a line along v = ½), or both (a
/// point): the line, cut as ring `k` is, as four sides.
fn collapsed_ring(
    b: &mut Builder,
    spacing: Spacing,
    inner: [f32; 2],
    k: u32,
    corners: &[[f32; 3]; 4],
    along_v: bool,
) -> Vec<Vec<(u32, f32)>> {
    let start = b.vertex(corners[0]);
    let (level, end) = if along_v { (inner[1], corners[3]) } else { (inner[0], corners[1]) };
    let mut line = vec![(start, 0.0)];
    if corners[0] != end {
        for &t in &spacing.cuts(level, k)[1..] {
            line.push((b.vertex(lerp(corners[0], end, t)), t));
        }
    }
    degenerate_sides(&line, along_v)
}

/// Cut positions read from the other end (a side run backwards).
fn reversed(cuts: &[f32]) -> Vec<f32> {
    cuts.iter().rev().map(|t| 1.0 - t).collect()
}

/// The four "sides" of a collapsed ring: a line from its start along u
/// (`along_v` false) or v, walked as a rectangle of zero width, each side
/// running counter-clockwise as a ring's do.
fn degenerate_sides(line: &[(u32, f32)], along_v: bool) -> Vec<Vec<(u32, f32)>> {
    let forward = line.to_vec();
    let backward: Vec<(u32, f32)> = line.iter().rev().map(|&(i, t)| (i, 1.0 - t)).collect();
    let (first, last) = (line[0], line[line.len() - 1]);
    // A point is a side of one vertex: the band fans the outer side to it.
    let (start, end) = (vec![(first.0, 0.0)], vec![(last.0, 0.0)]);
    if along_v {
        // Bottom: the line's start; right: up the line; top: its end; left: down it.
        vec![start, forward, end, backward]
    } else {
        vec![forward, end, backward, start]
    }
}

/// The `isolines` domain: `outer[0]` lines of constant v (always equal
/// spacing, v = 0 included and v = 1 not), each cut by `outer[1]`.
fn isolines(spacing: Spacing, outer: [f32; 4]) -> Tessellation {
    let mut b = Builder { coords: Vec::new(), indices: Vec::new() };
    let (_, lines) = Spacing::Equal.round(outer[0]);
    let cuts = spacing.cuts(outer[1], 0);
    for l in 0..lines {
        let v = l as f32 / lines as f32;
        let first = b.coords.len() as u32;
        for &u in &cuts {
            b.vertex([u, v, 0.0]);
        }
        for s in 0..cuts.len() as u32 - 1 {
            b.indices.extend([first + s, first + s + 1]);
        }
    }
    b.finish(TessPrimitive::Lines)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn layout(domain: Domain, spacing: Spacing) -> TessLayout {
        TessLayout { domain, spacing, clockwise: false, point_mode: false }
    }

    /// Twice the signed area of a triangle of domain points: (u, v) in the
    /// plane for quads; barycentric points on a triangle with u, v, w
    /// counter-clockwise.
    fn area(coords: &[[f32; 3]], tri: &[u32], barycentric: bool) -> f32 {
        let p = |i: u32| {
            let c = coords[i as usize];
            if barycentric { [c[1] - c[0] * 0.5 - c[2] * 0.5, (c[2] - c[0]) * 0.866] } else { [c[0], c[1]] }
        };
        let (a, b, c) = (p(tri[0]), p(tri[1]), p(tri[2]));
        (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    }

    fn triangle_count(t: &Tessellation) -> usize {
        t.indices.len() / 3
    }

    #[test]
    fn equal_spacing_triangles_give_the_specs_counts() {
        let l = layout(Domain::Triangles, Spacing::Equal);
        // All ones: one triangle.
        assert_eq!(triangle_count(&tessellate(&l, [1.0; 4], [1.0; 2])), 1);
        // Inner 2: a centre point and a ring of 6 triangles.
        assert_eq!(triangle_count(&tessellate(&l, [2.0; 4], [2.0; 2])), 6);
        // Inner 3: an inner triangle and a band of (3 + 1) × 3.
        assert_eq!(triangle_count(&tessellate(&l, [3.0; 4], [3.0; 2])), 13);
        // Outer 3, inner 5: bands (3 + 3) × 3 and (3 + 1) × 3, and the innermost triangle.
        let t = tessellate(&l, [3.0; 4], [5.0; 2]);
        assert_eq!(triangle_count(&t), 31);
        // Vertices: 9 on the outer ring, 9 on the next, 3 on the innermost.
        assert_eq!(t.coords.len(), 21);
        // Inner 1 with outer 2: the inner level reads as 1 + ε, two segments.
        assert_eq!(triangle_count(&tessellate(&l, [2.0, 1.0, 1.0, 0.0], [1.0; 2])), 1 + 1 + 2);
    }

    #[test]
    fn triangles_cover_the_domain_once_counter_clockwise() {
        for spacing in [Spacing::Equal, Spacing::FractionalEven, Spacing::FractionalOdd] {
            for (outer, inner) in [([3.0, 5.0, 2.0, 0.0], 5.0), ([7.3, 1.0, 4.5, 0.0], 2.7), ([64.0; 4], 64.0)] {
                let t = tessellate(&layout(Domain::Triangles, spacing), outer, [inner, 0.0]);
                let total: f32 = t.indices.chunks_exact(3).map(|tri| area(&t.coords, tri, true)).sum();
                let whole = area(&[[1., 0., 0.], [0., 1., 0.], [0., 0., 1.]], &[0, 1, 2], true);
                assert!(
                    (total - whole).abs() < 1e-3 * whole.abs(),
                    "{spacing:?} {outer:?} {inner}: {total} vs {whole}"
                );
                for tri in t.indices.chunks_exact(3) {
                    assert!(area(&t.coords, tri, true) >= -1e-6, "{spacing:?}: a clockwise triangle {tri:?}");
                }
                for c in &t.coords {
                    assert!((c[0] + c[1] + c[2] - 1.0).abs() < 1e-5 && c.iter().all(|x| *x >= -1e-6));
                }
            }
        }
    }

    #[test]
    fn quads_give_a_grids_count_and_cover_the_square() {
        let l = layout(Domain::Quads, Spacing::Equal);
        assert_eq!(triangle_count(&tessellate(&l, [1.0; 4], [1.0; 2])), 2);
        for n in 2..9 {
            let t = tessellate(&l, [n as f32; 4], [n as f32; 2]);
            assert_eq!(triangle_count(&t), 2 * n * n, "level {n}");
        }
        for (outer, inner) in
            [([3.0, 5.0, 2.0, 4.0], [6.0, 3.0]), ([1.0, 7.0, 1.0, 2.0], [5.0, 2.0]), ([4.0; 4], [2.0, 7.0])]
        {
            for spacing in [Spacing::Equal, Spacing::FractionalEven, Spacing::FractionalOdd] {
                let t = tessellate(&layout(Domain::Quads, spacing), outer, inner);
                let total: f32 = t.indices.chunks_exact(3).map(|tri| area(&t.coords, tri, false)).sum();
                assert!((total - 2.0).abs() < 1e-4, "{spacing:?} {outer:?} {inner:?}: twice the area {total}");
                let clockwise = t.indices.chunks_exact(3).filter(|tri| area(&t.coords, tri, false) < -1e-6).count();
                assert_eq!(clockwise, 0, "{spacing:?} {outer:?} {inner:?}");
            }
        }
    }

    #[test]
    fn fractional_spacing_rounds_to_even_or_odd_with_two_short_segments() {
        assert_eq!(Spacing::FractionalEven.round(2.5), (2.5, 4));
        assert_eq!(Spacing::FractionalOdd.round(2.5), (2.5, 3));
        assert_eq!(Spacing::FractionalOdd.round(1.0), (1.0, 1));
        assert_eq!(Spacing::Equal.round(100.0), (64.0, 64));
        let cuts = Spacing::FractionalOdd.cuts(3.5, 0);
        // n = 5: three segments of length 1 and two of .25, normalized by 3.5.
        let lengths: Vec<f32> = cuts.windows(2).map(|w| w[1] - w[0]).collect();
        let expected = [0.25, 1.0, 1.0, 1.0, 0.25].map(|l| l / 3.5);
        assert!(lengths.iter().zip(expected).all(|(a, b)| (a - b).abs() < 1e-6), "{lengths:?}");
    }

    #[test]
    fn isolines_point_mode_winding_and_discarded_patches() {
        let l = layout(Domain::Isolines, Spacing::Equal);
        let t = tessellate(&l, [4.0, 8.0, 0.0, 0.0], [0.0; 2]);
        assert_eq!((t.primitive, t.indices.len() / 2, t.coords.len()), (TessPrimitive::Lines, 32, 36));
        assert!(t.coords.iter().all(|c| c[1] < 1.0), "v = 1 is not a line");
        let points = TessLayout { point_mode: true, ..layout(Domain::Triangles, Spacing::Equal) };
        let t = tessellate(&points, [3.0; 4], [5.0; 2]);
        assert_eq!((t.primitive, t.indices.len()), (TessPrimitive::Points, 21));
        let cw = TessLayout { clockwise: true, ..layout(Domain::Triangles, Spacing::Equal) };
        let t = tessellate(&cw, [3.0; 4], [3.0; 2]);
        assert!(t.indices.chunks_exact(3).all(|tri| area(&t.coords, tri, true) <= 1e-6));
        for outer in [[0.0, 1.0, 1.0, 1.0], [f32::NAN, 1.0, 1.0, 1.0], [1.0, -1.0, 1.0, 1.0]] {
            assert!(tessellate(&layout(Domain::Triangles, Spacing::Equal), outer, [1.0; 2]).indices.is_empty());
        }
    }
}
