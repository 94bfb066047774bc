use super::*;
use crate::error::GeomError;
use crate::surfaces::{self, DiagonalPattern};

#[test]
fn two_triangles_have_one_interior_edge() {
    let m = SurfaceMesh::new(4, vec![[0, 1, 2], [0, 2, 3]]).unwrap();
    assert_eq!((m.vertex_count(), m.edge_count(), m.face_count()), (4, 5, 2));
    assert_eq!(m.euler_characteristic(), 1);
    assert_eq!(m.boundary_loops(), vec![vec![0, 1, 2, 3]]);
    let interior: Vec<_> = (0..5).filter(|&e| !m.is_boundary_edge(e)).collect();
    assert_eq!(interior.len(), 1);
    assert_eq!(m.edge_vertices(interior[0]), [2, 0]);
}

#[test]
fn outgoing_visits_fan_counter_clockwise() {
    // Vertex 0 surrounded by 1..=4 in CCW order, closed fan.
    let m = SurfaceMesh::new(5, vec![[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]]).unwrap();
    let heads: Vec<_> = m.outgoing(0).map(|h| m.head(h)).collect();
    assert_eq!(heads.len(), 4);
    // Consecutive heads follow the CCW order 1 → 2 → 3 → 4 → 1.
    for w in heads.windows(2) {
        assert_eq!(w[1], w[0] % 4 + 1);
    }
    assert!(!m.is_boundary_vertex(0));
    assert!(m.is_boundary_vertex(1));
    // A boundary vertex starts at its boundary half-edge and ends at the last face of the fan.
    let fan: Vec<_> = m.outgoing(1).map(|h| m.head(h)).collect();
    assert_eq!(fan, vec![2, 0]);
}

#[test]
fn rejects_non_manifold_and_misoriented_input() {
    let three_on_edge = vec![[0, 1, 2], [1, 0, 3], [0, 1, 4]];
    assert!(matches!(SurfaceMesh::new(5, three_on_edge), Err(GeomError::NonManifoldEdge { faces: 3, .. })));
    let flipped = vec![[0, 1, 2], [0, 1, 3]];
    assert!(matches!(SurfaceMesh::new(4, flipped), Err(GeomError::InconsistentOrientation { a: 0, b: 1, .. })));
    let bow_tie = vec![[0, 1, 2], [0, 3, 4]];
    assert!(matches!(SurfaceMesh::new(5, bow_tie), Err(GeomError::NonManifoldVertex { vertex: 0, .. })));
    assert!(matches!(SurfaceMesh::new(4, vec![[0, 1, 2]]), Err(GeomError::UnreferencedVertex { vertex: 3 })));
    assert!(matches!(SurfaceMesh::new(3, vec![[0, 1, 1]]), Err(GeomError::DegenerateFace { face: 0, .. })));
    assert!(matches!(SurfaceMesh::new(3, vec![[0, 1, 7]]), Err(GeomError::VertexOutOfRange { vertex: 7, .. })));
}

#[test]
fn two_closed_cones_sharing_a_vertex_are_rejected() {
    // Two tetrahedra glued at vertex 0 only: each star is a closed fan, together not one disk.
    let tet = |a, b, c| vec![[0, a, b], [0, b, c], [0, c, a], [a, c, b]];
    let mut faces = tet(1, 2, 3);
    faces.extend(tet(4, 5, 6));
    assert!(matches!(SurfaceMesh::new(7, faces), Err(GeomError::NonManifoldVertex { vertex: 0, .. })));
}

/// Euler characteristic, genus and boundary count of the generated surfaces (eqs. 1.1–1.4),
/// against the topology each generator is meant to produce.
#[test]
fn generated_surfaces_have_their_topology() {
    let cases: Vec<(&str, crate::Surface, i64, i64, usize)> = vec![
        ("grid", surfaces::rectangle_grid(1.0, 2.0, 5, 3, DiagonalPattern::Alternating).unwrap(), 1, 0, 1),
        ("union_jack", surfaces::rectangle_grid(1.0, 1.0, 4, 4, DiagonalPattern::UnionJack).unwrap(), 1, 0, 1),
        ("disk", surfaces::disk(1.0, 7, 3).unwrap(), 1, 0, 1),
        ("cylinder", surfaces::cylinder(1.0, 2.0, 8, 4).unwrap(), 0, 0, 2),
        ("catenoid", surfaces::catenoid_annulus(1.0, 1.2, 9, 5).unwrap(), 0, 0, 2),
        ("icosphere", surfaces::icosphere(1.0, 2).unwrap(), 2, 0, 0),
        ("torus", surfaces::torus(3.0, 1.0, 12, 7).unwrap(), 0, 1, 0),
        ("cube", surfaces::cube(2.0, 3).unwrap(), 2, 0, 0),
        ("pretzel", surfaces::pretzel(1.0, 2, 3).unwrap(), -2, 2, 0),
        ("octahedron", surfaces::octahedron().unwrap(), 2, 0, 0),
        ("tetrahedron", surfaces::tetrahedron().unwrap(), 2, 0, 0),
    ];
    for (name, s, chi, genus, b) in cases {
        assert_eq!(s.mesh.euler_characteristic(), chi, "{name}: χ");
        assert_eq!(s.mesh.genus(), genus, "{name}: genus");
        assert_eq!(s.mesh.boundary_component_count(), b, "{name}: boundary components");
        assert_eq!(s.mesh.connected_component_count(), 1, "{name}: components");
    }
}
