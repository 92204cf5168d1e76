//! How far one end of a body can stray from the body's rigid motion per
//! unit of strain energy: the end's compliance `K(x0) = ∫ w(r)² / (E A) dr`
//! (P-011-end-weights), with `|U(x0) − ū|² ≤ 2 S K(x0)`.
//!
//! For a free body `w(r)` is the fraction of the body's mass beyond the
//! section `r` as seen from `x0`; for a body with a fixed end, it is 1 on
//! the path from `x0` to that fixed end and 0 elsewhere. A segment's mass
//! per length is uniform, so `w` is linear along it and its piece of `K`
//! is exact: `L (w_a² + w_a w_b + w_b²) / (3 E A)`.

use std::collections::HashSet;

use foldhash::fast::FixedState;

use num_rational::BigRational;

use crate::network::{End, Network, NodeId, NodeKind, SegmentId, Side};
use crate::number::Number;

use super::super::Body;

/// A vertex of a body's graph, whose edges are its segments: a weld, or a
/// segment end that is not at a weld (a free or fixed end, or one end of
/// a contact or barrier, which does not join the body to anything).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
enum Vertex {
    Weld(NodeId),
    Open(End),
}

fn vertex(network: &Network, end: End) -> Vertex {
    let id = network.node_at(end);
    if network.node(id).kind == NodeKind::Weld {
        Vertex::Weld(id)
    } else {
        Vertex::Open(end)
    }
}

fn other(end: End) -> End {
    End {
        segment: end.segment,
        side: match end.side {
            Side::Left => Side::Right,
            Side::Right => Side::Left,
        },
    }
}

/// `L / (E A)` and the mass `rho A L` of a segment: all that `K` reads of
/// it, in the numbers `K` is computed in.
pub(crate) type Weights<'a, T> = &'a dyn Fn(SegmentId) -> (T, T);

/// [`Weights`] read off the scene's exact input values.
pub(crate) fn scene_weights(
    network: &Network,
) -> impl Fn(SegmentId) -> (BigRational, BigRational) + '_ {
    |s| {
        let seg = network.segment(s);
        (
            &seg.length / (&seg.modulus * &seg.area),
            seg.mass_per_length() * &seg.length,
        )
    }
}

/// `Σ L / (E A)` over a body: the compliance of any of its sections
/// against any other (the whole-body bound of P-011).
pub(crate) fn body_compliance<T: Number>(body: &Body, weights: Weights<'_, T>) -> T {
    body.segments
        .iter()
        .fold(T::zero(), |k, &s| k.plus(&weights(s).0))
}

/// A search of a body's graph from the vertex of one end: the vertices in
/// the order found, each with the end (at that vertex) of the segment it
/// was reached through and the position in `order` of the vertex it was
/// reached from. On a tree this is the tree rooted at the end; on a graph
/// with a cycle, one spanning tree of it.
struct Search {
    order: Vec<Found>,
    /// Whether the body's graph is a tree (no cycle of welded segments).
    tree: bool,
}

/// A vertex as the search found it.
struct Found {
    vertex: Vertex,
    /// Toward the root (none at the root): the end, at this vertex, of the
    /// segment it was reached through, and the position in the search's
    /// order of the vertex it was reached from.
    toward_root: Option<(End, usize)>,
}

impl Search {
    fn from(network: &Network, body: &Body, root: End) -> Self {
        let start = vertex(network, root);
        let mut seen: HashSet<Vertex, FixedState> =
            HashSet::with_capacity_and_hasher(body.segments.len() + 1, FixedState::default());
        seen.insert(start);
        let mut order: Vec<Found> = Vec::with_capacity(body.segments.len() + 1);
        let mut stack = vec![(start, None)];
        // The ends at a vertex in the order of the body's segments, left
        // before right (every end at a weld is the body's: welds are what
        // join segments into bodies).
        let mut ends: Vec<End> = Vec::new();
        while let Some((v, toward_root)) = stack.pop() {
            let here = order.len();
            order.push(Found {
                vertex: v,
                toward_root,
            });
            ends.clear();
            match v {
                Vertex::Weld(id) => ends.extend_from_slice(&network.node(id).ends),
                Vertex::Open(e) => ends.push(e),
            }
            ends.sort_by_key(|e| (e.segment, e.side == Side::Right));
            for &e in &ends {
                let far = other(e);
                let w = vertex(network, far);
                if seen.insert(w) {
                    stack.push((w, Some((far, here))));
                }
            }
        }
        // A connected graph is a tree iff it has one vertex more than edges.
        let tree = order.len() == body.segments.len() + 1;
        Search { order, tree }
    }
}

/// `K` of the end `end` of `body` (P-011-end-weights). `fixed` is the
/// fixed end the body's rigid motion is anchored to (`None` for a free
/// body). A free body whose welded segments form a cycle falls back on
/// `Σ L / (E A)` over the body, valid for any section.
pub(crate) fn end_compliance<T: Number>(
    network: &Network,
    body: &Body,
    end: End,
    fixed: Option<End>,
    weights: Weights<'_, T>,
) -> T {
    let search = Search::from(network, body, end);
    if let Some(f) = fixed {
        // `U(x0) − U(f) = ± ∫ eps` along the path: weight 1 on it.
        let target = vertex(network, f);
        let mut at = search
            .order
            .iter()
            .position(|found| found.vertex == target)
            .expect("the fixed end is in the body");
        let mut k = T::zero();
        while let Some((e, parent)) = search.order[at].toward_root {
            k = k.plus(&weights(e.segment).0);
            at = parent;
        }
        return k;
    }
    if !search.tree {
        return body_compliance(body, weights);
    }
    let total = body
        .segments
        .iter()
        .fold(T::zero(), |m, &s| m.plus(&weights(s).1));
    let three = T::from_integer(3);
    // Mass beyond each vertex (away from the root), children before parents,
    // by position in the search's order.
    let mut beyond: Vec<Option<T>> = vec![None; search.order.len()];
    let mut k = T::zero();
    for (at, found) in search.order.iter().enumerate().rev() {
        let Some((e, parent)) = found.toward_root else {
            continue;
        };
        let below = beyond[at].take().unwrap_or_else(T::zero);
        let (compliance, mass) = weights(e.segment);
        let w_far = below.divided_by(&total);
        let through = below.plus(&mass);
        let w_near = through.divided_by(&total);
        let square_mean = w_near
            .times(&w_near)
            .plus(&w_near.times(&w_far))
            .plus(&w_far.times(&w_far));
        k = k.plus(&compliance.times(&square_mean).divided_by(&three));
        let far = beyond[parent].get_or_insert_with(T::zero);
        *far = far.plus(&through);
    }
    k
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::q;
    use crate::results::bodies;
    use crate::scene::Scene;

    fn network(toml: &str) -> Network {
        Scene::from_toml_str(toml, "test")
            .expect("valid scene")
            .network
    }

    /// Three pieces welded at one node: a (L = 1, A = 1), b (L = 2, A = 1),
    /// c (L = 1, A = 2), all E = rho = 1; `a_left` (a barrier or a fixed
    /// end) holds a.left, b.right is free and c.right meets a barrier.
    fn star(a_left: &str) -> Network {
        network(&format!(
            r#"
            [[segment]]
            name = "a"
            length = "1"
            area = "1"
            [[segment]]
            name = "b"
            length = "2"
            area = "1"
            [[segment]]
            name = "c"
            length = "1"
            area = "2"
            [[node]]
            name = "a_left"
            kind = "{a_left}"
            ends = ["a.left"]
            [[node]]
            name = "star"
            kind = "weld"
            ends = ["a.right", "b.left", "c.left"]
            [[node]]
            name = "bf"
            kind = "free"
            ends = ["b.right"]
            [[node]]
            name = "cf"
            kind = "barrier"
            ends = ["c.right"]
            "#
        ))
    }

    fn end(net: &Network, spec: &str) -> End {
        let (name, side) = spec.split_once('.').unwrap();
        End {
            segment: net.find_segment(name).unwrap(),
            side: if side == "left" {
                Side::Left
            } else {
                Side::Right
            },
        }
    }

    fn k_of(net: &Network, at: &str, fixed: Option<&str>) -> BigRational {
        let e = end(net, at);
        let body = bodies(net)
            .into_iter()
            .find(|b| b.segments.contains(&e.segment))
            .unwrap();
        end_compliance(
            net,
            &body,
            e,
            fixed.map(|f| end(net, f)),
            &scene_weights(net),
        )
    }

    /// One segment (L = 3, A = 2, E = 1): `w` falls from 1 to 0 along it,
    /// `K = ∫_0^L (1 − x/L)² / (E A) dx = L / (3 E A) = 1/2`, at either end.
    #[test]
    fn a_uniform_rod_end_has_a_third_of_its_compliance() {
        let net = network(
            r#"
            [[segment]]
            name = "bar"
            length = "3"
            area = "2"
            [[node]]
            name = "a"
            kind = "free"
            ends = ["bar.left"]
            [[node]]
            name = "b"
            kind = "barrier"
            ends = ["bar.right"]
            "#,
        );
        assert_eq!(k_of(&net, "bar.left", None), q("1/2"));
        assert_eq!(k_of(&net, "bar.right", None), q("1/2"));
    }

    /// The seed's stepped rod (Example 1: rod2 A = λ = 3, L = l2 = 2/5;
    /// rod3 A = 1, L = l3 = 2/5; E = rho = 1), M = λ l2 + l3 = 8/5.
    /// At the contact end (rod2.left), with `m = l3 / M = 1/4`:
    /// `K = l2 (1 + m + m²) / (3 λ) + l3 m² / 3 = (2/5)(21/16)/9 +
    /// (2/5)(1/16)/3 = 7/120 + 1/120 = 1/15`.
    /// At the barrier end (rod3.right), with `n = λ l2 / M = 3/4`:
    /// `K = l3 (1 + n + n²) / 3 + l2 n² / (3 λ) = (2/5)(37/16)/3 +
    /// (2/5)(9/16)/9 = 37/120 + 1/40 = 1/3`.
    /// The whole-body compliance is `l2/λ + l3 = 8/15`.
    #[test]
    fn the_seed_stepped_rod_at_its_contact_and_barrier_ends() {
        let net = Scene::seed_example_1().network;
        assert_eq!(k_of(&net, "rod2.left", None), q("1/15"));
        assert_eq!(k_of(&net, "rod3.right", None), q("1/3"));
        // The striker alone: L = 1/5, A = 9: (1/5)/(3·9) = 1/135.
        assert_eq!(k_of(&net, "rod1.right", None), q("1/135"));
    }

    /// Three pieces welded at one node (a star; all E = rho = 1):
    /// a (L = 1, A = 1), b (L = 2, A = 1), c (L = 1, A = 2); masses 1, 2, 2,
    /// M = 5. Seen from a.left: along a, w falls from 1 to 4/5 (b and c lie
    /// beyond the weld); along b, from 2/5 to 0; along c, from 2/5 to 0.
    /// K = (1 + 4/5 + 16/25)/3 + 2 (4/25)/3 + 1 (4/25)/(3·2)
    ///   = 61/75 + 8/75 + 2/75 = 71/75.
    /// Seen from c.right: along c, 1 to 3/5; b: 2/5 to 0; a: 1/5 to 0.
    /// K = (1/2)(1 + 3/5 + 9/25)/3 + 2 (4/25)/3 + (1/25)/3
    ///   = 49/150 + 16/150 + 2/150 = 67/150.
    #[test]
    fn a_three_piece_star_body() {
        let net = star("barrier");
        assert_eq!(k_of(&net, "a.left", None), q("71/75"));
        assert_eq!(k_of(&net, "c.right", None), q("67/150"));
    }

    /// A body with a fixed end: a (L = 1, A = 1) fixed at its left, welded
    /// to b (L = 2, A = 1) and c (L = 1, A = 2) at one node. From c.right
    /// the path to the fixed end runs through c and a only:
    /// K = 1/2 + 1 = 3/2; b (2/1) is off the path.
    #[test]
    fn a_fixed_body_counts_the_path_to_its_fixed_end_only() {
        let net = star("fixed");
        assert_eq!(k_of(&net, "c.right", Some("a.left")), q("3/2"));
    }

    /// b and c welded at both ends form a ring (a hangs off it): a section
    /// of b or c does not cut the body in two, so the free body falls back
    /// on Σ L / (E A) = 1 + 1/2 + 1.
    #[test]
    fn a_free_ring_falls_back_on_the_whole_body() {
        let net = network(
            r#"
            [[segment]]
            name = "a"
            length = "1"
            area = "1"
            [[segment]]
            name = "b"
            length = "1"
            area = "2"
            [[segment]]
            name = "c"
            length = "1"
            area = "1"
            [[node]]
            name = "w1"
            kind = "weld"
            ends = ["a.right", "b.left", "c.left"]
            [[node]]
            name = "w2"
            kind = "weld"
            ends = ["b.right", "c.right"]
            [[node]]
            name = "wall"
            kind = "barrier"
            ends = ["a.left"]
            "#,
        );
        assert_eq!(k_of(&net, "a.left", None), q("5/2"));
    }
}
