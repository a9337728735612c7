//! The analytic shapes and hair: counts, unit outward normals, winding,
//! tangents, exact normals.

mod common;

use common::{assert_well_formed, assert_winding_agrees, min_outward_cosine};
use shadelab_geometry::{
    HairParams, QuadPlane, SphereTangent, Surface, Vec2, Vec3, cone, cube, cylinder, disk, hair, limits, quad, sphere,
    torus, triangles,
};

#[test]
fn sphere_counts_normals_and_exact_normals() {
    for (slices, stacks) in [(3, 2), (4, 3), (32, 16), (17, 9)] {
        let m = sphere(2.0, slices, stacks, SphereTangent::AroundAxis);
        let name = format!("sphere({slices}, {stacks})");
        assert_eq!(m.vertex_count(), ((slices + 1) * (stacks + 1)) as usize, "{name}");
        assert_eq!(m.triangle_count(), (2 * slices * (stacks - 1)) as usize, "{name}");
        assert_well_formed(&name, &m);
        assert_winding_agrees(&name, &m);
        assert!(min_outward_cosine(&m, |p| p) > 0.99999, "{name}");
        let surface = m.surface.unwrap();
        assert_eq!(surface, Surface::Sphere { radius: 2.0 });
        for ((p, n), uv) in m.positions.iter().zip(&m.normals).zip(&m.tex_coords) {
            assert!((p.length() - 2.0).abs() < 1e-5);
            let exact = surface.normal_at(*p, *uv, 0);
            assert!((exact - *n).length() < 1e-6, "{name}: {n} vs {exact} at {p}");
        }
    }
}

#[test]
fn sphere_poles_are_on_y_and_exact() {
    let m = sphere(1.0, 8, 4, SphereTangent::AroundAxis);
    assert_eq!(m.normals[0], Vec3::NEG_Y);
    assert_eq!(*m.normals.last().unwrap(), Vec3::Y);
    assert_eq!(m.positions[0], Vec3::NEG_Y);
    // The seam column repeats the first exactly: no crack.
    for row in 0..5 {
        assert_eq!(m.positions[row * 9], m.positions[row * 9 + 8]);
    }
    // The front of the sphere (+Z) is in the middle of the texture.
    let front = m.positions.iter().position(|p| (*p - Vec3::Z).length() < 1e-6).unwrap();
    assert_eq!(m.tex_coords[front], Vec2::new(0.5, 0.5));
}

#[test]
fn sphere_tangent_fields() {
    let around = sphere(1.0, 24, 12, SphereTangent::AroundAxis);
    let poles = sphere(1.0, 24, 12, SphereTangent::TowardPoles);
    assert_well_formed("around", &around);
    assert_well_formed("poles", &poles);
    let (ta, tp) = (around.tangents.clone().unwrap(), poles.tangents.unwrap());
    for v in 0..around.vertex_count() {
        let p = around.positions[v];
        // Around the axis: horizontal, perpendicular to the polar arc.
        assert!(ta[v].y.abs() < 1e-6);
        assert!(ta[v].dot(tp[v]).abs() < 1e-6, "the two fields are perpendicular");
        // Toward the poles: in the plane through the axis and the point, and
        // heading north (+Y) except at the north pole itself.
        let meridian_normal = Vec3::new(p.x, 0.0, p.z).cross(Vec3::Y);
        if meridian_normal.length() > 1e-3 {
            assert!(tp[v].dot(meridian_normal.normalize()).abs() < 1e-5);
            assert!(tp[v].y > 0.0);
        }
    }
}

#[test]
fn torus_counts_normals_and_exact_normals() {
    for (slices, rings) in [(3, 3), (8, 16), (24, 48)] {
        let (major, minor) = (1.0, 0.25);
        let m = torus(major, minor, slices, rings);
        let name = format!("torus({slices}, {rings})");
        assert_eq!(m.vertex_count(), ((slices + 1) * (rings + 1)) as usize);
        assert_eq!(m.triangle_count(), (2 * slices * rings) as usize);
        assert_well_formed(&name, &m);
        assert_winding_agrees(&name, &m);
        let tube_centre = |p: Vec3| Vec3::new(p.x, p.y, 0.0).normalize() * major;
        assert!(min_outward_cosine(&m, |p| p - tube_centre(p)) > 0.99999, "{name}");
        let surface = m.surface.unwrap();
        for ((p, n), uv) in m.positions.iter().zip(&m.normals).zip(&m.tex_coords) {
            assert!(((*p - tube_centre(*p)).length() - minor).abs() < 1e-5);
            let exact = surface.normal_at(*p, *uv, 0);
            assert!((exact - *n).length() < 1e-5, "{name}: {n} vs {exact} at {p}");
        }
        // Tangents run around the Z axis.
        for (p, t) in m.positions.iter().zip(m.tangents.as_ref().unwrap()) {
            assert!(t.z.abs() < 1e-6 && t.dot(*p).abs() < 1e-5);
        }
    }
}

#[test]
fn cube_faces() {
    let m = cube(2.0, 4.0, 6.0);
    assert_eq!(m.vertex_count(), 24);
    assert_eq!(m.triangle_count(), 12);
    assert_well_formed("cube", &m);
    assert_winding_agrees("cube", &m);
    let b = m.bounds();
    assert_eq!((b.min, b.max), (Vec3::new(-1.0, -2.0, -3.0), Vec3::new(1.0, 2.0, 3.0)));
    let surface = m.surface.unwrap();
    for (p, n) in m.positions.iter().zip(&m.normals) {
        // Each vertex lies on the face its normal names.
        assert_eq!(p.dot(*n), (b.max * *n).abs().max_element());
    }
    for face in 0..6 {
        let corners = &m.positions[4 * face..4 * face + 4];
        let centre = corners.iter().copied().sum::<Vec3>() / 4.0;
        let n = m.normals[4 * face];
        assert!(m.normals[4 * face..4 * face + 4].iter().all(|m| *m == n));
        assert_eq!(surface.normal_at(centre, Vec2::ZERO, 0), n);
    }
    let mut axes: Vec<_> = m.normals.iter().map(|n| n.to_array()).collect();
    axes.dedup();
    assert_eq!(axes.len(), 6);
}

#[test]
fn quads_in_each_plane() {
    let cases = [
        (QuadPlane::XY, Vec3::Z, Vec3::X, Vec3::Y),
        (QuadPlane::XZ, Vec3::Y, Vec3::X, Vec3::NEG_Z),
        (QuadPlane::YZ, Vec3::X, Vec3::NEG_Z, Vec3::Y),
    ];
    for (plane, normal, s, t) in cases {
        let m = quad(plane, 0.5, 2.0, 3, 2);
        let name = format!("{plane:?}");
        assert_eq!(m.vertex_count(), 12);
        assert_eq!(m.triangle_count(), 12);
        assert_well_formed(&name, &m);
        assert_winding_agrees(&name, &m);
        for ((p, n), uv) in m.positions.iter().zip(&m.normals).zip(&m.tex_coords) {
            assert_eq!(*n, normal);
            assert_eq!(p.dot(normal), 0.5, "{name}: offset along the normal");
            // s and t run along the documented axes, 0..1 over ±2.
            assert!((p.dot(s) - (uv.x * 4.0 - 2.0)).abs() < 1e-6, "{name}");
            assert!((p.dot(t) - (uv.y * 4.0 - 2.0)).abs() < 1e-6, "{name}");
        }
        assert_eq!(m.surface, Some(Surface::Plane { normal }));
    }
}

#[test]
fn cylinder_cone_disk() {
    for slices in [3, 7, 32] {
        let c = cylinder(0.5, 2.0, slices);
        let name = format!("cylinder({slices})");
        assert_eq!(c.vertex_count(), (4 * slices + 4) as usize);
        assert_eq!(c.triangle_count(), (4 * slices) as usize);
        assert_well_formed(&name, &c);
        assert_winding_agrees(&name, &c);
        let b = c.bounds();
        assert!((b.min.z, b.max.z) == (0.0, 2.0), "{name}: along +Z from 0");
        let s = c.surface.unwrap();
        for (p, n) in c.positions.iter().zip(&c.normals) {
            // Side vertices point away from the axis, caps along it.
            if n.z == 0.0 {
                assert!((Vec3::new(p.x, p.y, 0.0).normalize() - *n).length() < 1e-6);
            } else {
                assert_eq!(n.z, if p.z == 0.0 { -1.0 } else { 1.0 });
            }
            let inside = *p * Vec3::new(0.99, 0.99, 1.0);
            let exact = s.normal_at(inside, Vec2::ZERO, 0);
            if p.x.hypot(p.y) < 0.49 {
                assert_eq!(exact, *n, "{name}: cap at {p}");
            }
        }

        let k = cone(1.0, 2.0, slices);
        let name = format!("cone({slices})");
        assert_eq!(k.vertex_count(), (3 * slices + 2) as usize);
        assert_eq!(k.triangle_count(), (2 * slices) as usize);
        assert_well_formed(&name, &k);
        assert_winding_agrees(&name, &k);
        let b = k.bounds();
        assert!((b.min.z, b.max.z) == (0.0, 2.0), "{name}: base at 0, apex at 2");
        let s = k.surface.unwrap();
        for ((p, n), uv) in k.positions.iter().zip(&k.normals).zip(&k.tex_coords) {
            if n.z > 0.0 && p.z == 0.0 {
                // A base vertex of the side: the exact slanted normal.
                let exact = s.normal_at(*p + Vec3::Z * 1e-3, *uv, 0);
                assert!((exact - *n).length() < 1e-5, "{name}: {n} vs {exact}");
                assert!((n.z - 1.0 / 5f32.sqrt()).abs() < 1e-6, "slope of r = 1, h = 2");
            }
        }

        let d = disk(1.5, slices);
        let name = format!("disk({slices})");
        assert_eq!(d.vertex_count(), (slices + 1) as usize);
        assert_eq!(d.triangle_count(), slices as usize);
        assert_well_formed(&name, &d);
        assert_winding_agrees(&name, &d);
        assert!(d.normals.iter().all(|n| *n == Vec3::Z));
        assert!(d.positions.iter().all(|p| p.z == 0.0 && p.length() <= 1.5 + 1e-6));
    }
}

#[test]
fn listed_triangles_are_flat_and_wound_as_written() {
    // Counter-clockwise from +Z, then the same corners clockwise, then a
    // degenerate one; the lone corner at the end is no triangle.
    let (a, b, c) = (Vec3::ZERO, Vec3::new(2.0, 0.0, 0.0), Vec3::new(0.0, 3.0, 0.0));
    let m = triangles(&[a, b, c, a, c, b, a, a, b, Vec3::ONE]);
    assert_well_formed("triangles", &m);
    assert_eq!((m.vertex_count(), m.triangle_count()), (9, 3));
    assert_eq!(m.positions[..3], [a, b, c]);
    assert_eq!(m.normals[..3], [Vec3::Z; 3]);
    assert_eq!(m.normals[3..6], [Vec3::NEG_Z; 3]);
    assert_eq!(m.normals[6..], [Vec3::Z; 3], "a degenerate triangle faces +Z");
    assert_eq!(m.tangents.as_ref().unwrap()[0], Vec3::X, "along the first edge");
    assert!(m.tex_coords.iter().all(|t| *t == Vec2::ZERO));
    assert_eq!(m.indices, (0..9).collect::<Vec<u32>>());
    assert!(m.surface.is_none());
}

#[test]
fn counts_are_clamped_not_trusted() {
    // Minimums.
    assert_eq!(sphere(1.0, 0, 0, SphereTangent::AroundAxis).triangle_count(), 2 * 3);
    assert_eq!(torus(1.0, 0.2, 0, 1).triangle_count(), 2 * 3 * 3);
    assert_eq!(quad(QuadPlane::XY, 0.0, 1.0, 0, 0).triangle_count(), 2);
    assert_eq!(disk(1.0, 1).triangle_count(), 3);
    assert_eq!(hair(&HairParams { segments: 0, count: 1, ..Default::default() }).triangle_count(), 2);
    // Maxima: u32::MAX is lowered to the documented limit.
    let m = cylinder(1.0, 1.0, u32::MAX);
    assert_eq!(m.triangle_count(), 4 * limits::MAX_SEGMENTS as usize);
    let h = hair(&HairParams { count: u32::MAX, segments: u32::MAX, ..Default::default() });
    assert_eq!(h.triangle_count(), (2 * limits::MAX_HAIR_STRANDS * limits::MAX_HAIR_SEGMENTS) as usize);
}

#[test]
fn negative_sizes_are_used_by_magnitude() {
    let m = sphere(-2.0, 8, 4, SphereTangent::AroundAxis);
    assert_well_formed("negative sphere", &m);
    assert!(min_outward_cosine(&m, |p| p) > 0.9999);
    assert_winding_agrees("negative cube", &cube(-1.0, 1.0, -1.0));
}

#[test]
fn hair_ribbons_carry_strand_tangents() {
    let params = HairParams::default();
    let m = hair(&params);
    let per_strand = 2 * (params.segments as usize + 1);
    assert_eq!(m.vertex_count(), params.count as usize * per_strand);
    assert_eq!(m.triangle_count(), (params.count * params.segments * 2) as usize);
    assert_well_formed("hair", &m);
    assert_winding_agrees("hair", &m);
    // Normals face away from the head.
    assert!(min_outward_cosine(&m, |p| p) > 0.0);
    let tangents = m.tangents.as_ref().unwrap();
    for strand in 0..params.count as usize {
        let base = strand * per_strand;
        for k in 0..params.segments as usize {
            let (a, b) = (base + 2 * k, base + 2 * k + 2);
            // Both sides of a ribbon carry the strand's tangent, which points
            // along the strand (root to tip).
            assert_eq!(tangents[a], tangents[a + 1]);
            let along = (m.positions[b] + m.positions[b + 1]) - (m.positions[a] + m.positions[a + 1]);
            assert!(tangents[a].dot(along.normalize()) > 0.5, "strand {strand} point {k}");
        }
        // Strands stay outside the head (the root sits on it).
        for v in base..base + per_strand {
            assert!(m.positions[v].length() > params.radius - params.width);
        }
    }
}

#[test]
fn hair_is_deterministic_for_a_seed() {
    let p = HairParams { count: 50, ..Default::default() };
    assert_eq!(hair(&p), hair(&p));
    let other = hair(&HairParams { seed: 2, ..p });
    assert_ne!(hair(&p).positions, other.positions);
    // More strands keep the first ones as they were.
    let more = hair(&HairParams { count: 60, ..p });
    let first = hair(&p);
    assert_eq!(first.positions[..], more.positions[..first.vertex_count()]);
}

#[test]
fn straight_hair_is_straight_and_curly_hair_is_not() {
    let straight = hair(&HairParams { count: 20, curl: 0.0, ..Default::default() });
    let curly = hair(&HairParams { count: 20, curl: 3.0, ..Default::default() });
    let turning = |m: &shadelab_geometry::Mesh| {
        let t = m.tangents.as_ref().unwrap();
        let per = 2 * (16 + 1);
        let mut total = 0.0;
        for s in 0..20 {
            for k in 0..16 {
                total += t[s * per + 2 * k].angle_between(t[s * per + 2 * k + 2]);
            }
        }
        total / 20.0
    };
    // Gravity alone turns a strand about one radian; three turns of curl much more.
    assert!(turning(&straight) < 1.5, "{}", turning(&straight));
    assert!(turning(&curly) > 3.0, "{}", turning(&curly));
}
