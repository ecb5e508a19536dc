"""Brute-force numpy references of the six developability energies, straight from the definitions of
Stein, Grinspun, Crane 2018 (eq. 1-6, App. B.4, B.5, B.5.1) and the conventions documented in docs/filters.md.
Deliberately simple and independent of the C++ code (no prefix sums, no shared helpers).
"""
import itertools

import numpy as np


def face_geometry(points, faces):
    a, b, c = (points[faces[:, k]] for k in range(3))
    cross = np.cross(b - a, c - a)
    double_area = np.linalg.norm(cross, axis=1)
    normals = cross / np.where(double_area > 0, double_area, 1.0)[:, None]

    def angle(u, v):
        return np.arctan2(np.linalg.norm(np.cross(u, v), axis=1), np.einsum("ij,ij->i", u, v))

    angles = np.stack([angle(b - a, c - a), angle(c - b, a - b), angle(a - c, b - c)], axis=1)
    return normals, 0.5 * double_area, angles


def cyclic_stars(faces, n):
    """For each interior vertex, its faces (and corners) in cyclic order; None for boundary vertices."""
    corners = [[] for _ in range(n)]
    for f, face in enumerate(faces):
        for c in range(3):
            corners[face[c]].append((f, c))
    edge_count = {}
    for face in faces:
        for c in range(3):
            key = tuple(sorted((face[c], face[(c + 1) % 3])))
            edge_count[key] = edge_count.get(key, 0) + 1
    boundary = np.zeros(n, dtype=bool)
    for (u, v), count in edge_count.items():
        if count == 1:
            boundary[u] = boundary[v] = True
    stars = []
    for v in range(n):
        if boundary[v] or not corners[v]:
            stars.append(None)
            continue
        by_next = {faces[f][(c + 1) % 3]: (f, c) for f, c in corners[v]}
        f, c = corners[v][0]
        order = []
        for _ in range(len(corners[v])):
            order.append((f, c))
            f, c = by_next[faces[f][(c + 2) % 3]]  # the face after f shares edge v -> prev(f)
        assert (f, c) == corners[v][0] and len(set(order)) == len(order)
        stars.append(order)
    return stars, boundary


def covariance(N, theta, **_):
    A = sum(t * np.outer(x, x) for x, t in zip(N, theta))
    return np.linalg.eigvalsh(A)[0]


def arcs(k):
    """All bipartitions of a cyclic sequence of k items into two contiguous arcs (k(k-1)/2)."""
    for a in range(k):
        for b in range(a + 1, k):
            inside = list(range(a, b))
            outside = list(range(b, k)) + list(range(0, a))
            yield inside, outside


def combinatorial(N, **_):
    best = np.inf
    for p1, p2 in arcs(len(N)):
        value = 0.0
        for part in (p1, p2):
            X = N[part]
            value += np.sum(np.sum((X - X.mean(axis=0)) ** 2, axis=1)) / len(part)
        best = min(best, value)
    return best


def combinatorial_max(N, **_):
    best = np.inf
    for p1, p2 in arcs(len(N)):
        value = 0.0
        for part in (p1, p2):
            X = N[part]
            value = max(value, max(np.sum((x - y) ** 2) for x in X for y in X))
        best = min(best, value)
    return best


def covariance_max(N, **_):
    """min over unit u of max_f <u, N_f>^2, evaluated at the circumcentres of all triples of the
    sites +-N_f (App. B.4) and, for the flat and hinge cases, at u perpendicular to pairs."""
    sites = np.concatenate([N, -N])
    candidates = []
    for a, b, c in itertools.combinations(range(len(sites)), 3):
        w = np.cross(sites[b] - sites[a], sites[c] - sites[a])
        if np.linalg.norm(w) > 1e-12:
            candidates.append(w / np.linalg.norm(w))
    for a, b in itertools.combinations(range(len(N)), 2):
        w = np.cross(N[a], N[b])
        if np.linalg.norm(w) > 1e-12:
            candidates.append(w / np.linalg.norm(w))
    if not candidates:  # all normals parallel: any u perpendicular to them gives 0
        return 0.0
    W = np.array(candidates)
    return float(np.min(np.max((W @ N.T) ** 2, axis=1)))


def log_mapped_normals(N, area):
    """N_i = area-weighted vertex normal; N~_f = phi_f v_f in a tangent basis (App. B.5), as 2D points."""
    Ni = (area[:, None] * N).sum(axis=0)
    Ni /= np.linalg.norm(Ni)
    helper = np.array([1.0, 0.0, 0.0]) if abs(Ni[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    t1 = np.cross(Ni, helper)
    t1 /= np.linalg.norm(t1)
    t2 = np.cross(Ni, t1)
    points = []
    for n in N:
        tangential = n - n.dot(Ni) * Ni
        phi = np.arctan2(np.linalg.norm(np.cross(Ni, n)), Ni.dot(n))
        length = np.linalg.norm(tangential)
        v = tangential / length if length > 0 else np.zeros(3)
        points.append([phi * v.dot(t1), phi * v.dot(t2)])
    return np.array(points)


def intrinsic_covariance(N, theta, area, **_):
    P = log_mapped_normals(N, area)
    A = sum(t * np.outer(p, p) for p, t in zip(P, theta))
    return np.linalg.eigvalsh(A)[0]


def intrinsic_max_width(N, area, **_):
    """Squared minimum width of the convex hull of the log-mapped normals (no +- symmetrization):
    the minimum over directions perpendicular to the differences of pairs of points."""
    P = log_mapped_normals(N, area)
    best = np.inf
    for a, b in itertools.combinations(range(len(P)), 2):
        d = P[b] - P[a]
        if np.linalg.norm(d) < 1e-14:
            continue
        u = np.array([-d[1], d[0]]) / np.linalg.norm(d)
        projection = P @ u
        best = min(best, (projection.max() - projection.min()) ** 2)
    return 0.0 if best == np.inf else best


DEFINITIONS = {
    "Covariance": covariance,
    "CovarianceMax": covariance_max,
    "Combinatorial": combinatorial,
    "CombinatorialMax": combinatorial_max,
    "IntrinsicCovariance": intrinsic_covariance,
    "IntrinsicMaxWidth": intrinsic_max_width,
}


def reference_terms(points, faces, energy):
    """Per-vertex terms of `energy`: zero at boundary vertices and vertices with fewer than 4 faces."""
    normals, areas, angles = face_geometry(points, faces)
    stars, _ = cyclic_stars(faces, len(points))
    terms = np.zeros(len(points))
    definition = DEFINITIONS[energy]
    for v, star in enumerate(stars):
        if star is None or len(star) < 4:
            continue
        f = np.array([s[0] for s in star])
        c = np.array([s[1] for s in star])
        terms[v] = definition(N=normals[f], theta=angles[f, c], area=areas[f])
    return terms
