package org.retarget.skeleton;

import java.util.Arrays;

/**
 * Distances in a forest whose vertices are numbered parents first ({@code parent(v) < v}, −1 for a
 * root), each vertex's edge to its parent weighted by a length ℓ(v) (a root's is not counted):
 * <ul>
 * <li>the depth d(v), the number of edges from v's root to v;</li>
 * <li>the root distance R(v) = Σ ℓ(w) over the vertices w below the root on the way down to v;</li>
 * <li>the lowest common ancestor lca(u, v), by binary lifting: {@code up[k][v]} is v's 2^k-th
 *     ancestor, so a query climbs O(log n) steps and the table holds n·⌈log₂ n⌉ ints;</li>
 * <li>the tree path between u and v in edges, d(u) + d(v) − 2·d(lca), and in length,
 *     R(u) + R(v) − 2·R(lca) (the paper's τ_uv, Section IV, the sum of the bone lengths along the
 *     unique path), computed as (R(u) − R(lca)) + (R(v) − R(lca)) so that a path over zero-length
 *     edges only is exactly 0.</li>
 * </ul>
 * Nothing is stored per pair, so a rig of n vertices costs O(n log n) memory whatever n² is.
 * Immutable; {@link #withLengths} shares the topology.
 */
public final class TreeDistances {
    private final int[] parent;
    private final int[] depth;
    private final int[] root;
    private final int[][] up;
    private final double[] rootDistance;
    private final int diameterEdges;

    private TreeDistances(int[] parent, int[] depth, int[] root, int[][] up, double[] rootDistance, int diameterEdges) {
        this.parent = parent;
        this.depth = depth;
        this.root = root;
        this.up = up;
        this.rootDistance = rootDistance;
        this.diameterEdges = diameterEdges;
    }

    /**
     * The forest of {@code parents} (copied; {@code parents[v] < v}, −1 for a root) with edge lengths
     * {@code edgeLength[v]} for the edge from {@code parents[v]} to v (ignored at a root).
     */
    public static TreeDistances of(int[] parents, double[] edgeLength) {
        int n = parents.length;
        int[] p = parents.clone();
        int[] d = new int[n];
        int[] r = new int[n];
        for (int v = 0; v < n; v++) {
            if (p[v] >= v || p[v] < -1) {
                throw new IllegalArgumentException("vertex " + v + " has parent " + p[v] + " (expected −1 or below " + v + ")");
            }
            d[v] = p[v] < 0 ? 0 : d[p[v]] + 1;
            r[v] = p[v] < 0 ? v : r[p[v]];
        }
        return new TreeDistances(p, d, r, ancestors(p), rootDistances(p, edgeLength), diameter(p));
    }

    /** The binary-lifting table: {@code up[k][v]} is v's ancestor 2^k edges up, −1 above the root. */
    private static int[][] ancestors(int[] p) {
        int n = p.length;
        int levels = 1;
        while ((1 << levels) < n) {
            levels++;
        }
        int[][] up = new int[levels][];
        up[0] = p;
        for (int k = 1; k < levels; k++) {
            up[k] = doubled(up[k - 1]);
        }
        return up;
    }

    /** The ancestor twice as far up as {@code prev} gives, per vertex. */
    private static int[] doubled(int[] prev) {
        int[] next = new int[prev.length];
        for (int v = 0; v < prev.length; v++) {
            next[v] = prev[v] < 0 ? -1 : prev[prev[v]];
        }
        return next;
    }

    /** The tree of {@code skeleton} weighted by its bone lengths ‖χ(v)‖. */
    public static TreeDistances of(Skeleton skeleton) {
        int n = skeleton.vertexCount();
        int[] parents = new int[n];
        double[] lengths = new double[n];
        for (int v = 0; v < n; v++) {
            parents[v] = skeleton.parent(v);
            lengths[v] = parents[v] < 0 ? 0 : skeleton.boneLength(v);
        }
        return of(parents, lengths);
    }

    /** The same forest with other edge lengths ({@code edgeLength[v]} for the edge above v). */
    public TreeDistances withLengths(double[] edgeLength) {
        return new TreeDistances(parent, depth, root, up, rootDistances(parent, edgeLength), diameterEdges);
    }

    private static double[] rootDistances(int[] parent, double[] edgeLength) {
        if (edgeLength.length != parent.length) {
            throw new IllegalArgumentException("expected " + parent.length + " edge lengths, was " + edgeLength.length);
        }
        double[] r = new double[parent.length];
        for (int v = 0; v < parent.length; v++) {
            r[v] = parent[v] < 0 ? 0 : r[parent[v]] + edgeLength[v];
        }
        return r;
    }

    /** The longest path in edges: at each vertex, the two tallest child subtrees joined through it. */
    private static int diameter(int[] parent) {
        int[] height = new int[parent.length];
        int[] second = new int[parent.length];
        int best = 0;
        for (int v = parent.length - 1; v >= 0; v--) {
            best = Math.max(best, height[v] + second[v]);
            int p = parent[v];
            if (p >= 0) {
                int h = height[v] + 1;
                if (h > height[p]) {
                    second[p] = height[p];
                    height[p] = h;
                } else if (h > second[p]) {
                    second[p] = h;
                }
            }
        }
        return best;
    }

    public int vertexCount() {
        return parent.length;
    }

    public int parent(int v) {
        return parent[v];
    }

    /** d(v): edges from v's root down to v. */
    public int depth(int v) {
        return depth[v];
    }

    /** The root of v's tree. */
    public int root(int v) {
        return root[v];
    }

    /** R(v): the edge lengths summed from v's root down to v. */
    public double rootDistance(int v) {
        return rootDistance[v];
    }

    /** The ancestor of {@code v} at depth {@code targetDepth} (≤ d(v)). */
    private int ancestorAtDepth(int v, int targetDepth) {
        int climb = depth[v] - targetDepth;
        for (int k = 0; climb > 0; k++, climb >>>= 1) {
            if ((climb & 1) != 0) {
                v = up[k][v];
            }
        }
        return v;
    }

    /** The lowest common ancestor of {@code a} and {@code b} (either may be it), or −1 in different trees. */
    public int lowestCommonAncestor(int a, int b) {
        if (root[a] != root[b]) {
            return -1;
        }
        if (depth[a] > depth[b]) {
            a = ancestorAtDepth(a, depth[b]);
        } else if (depth[b] > depth[a]) {
            b = ancestorAtDepth(b, depth[a]);
        }
        if (a == b) {
            return a;
        }
        for (int k = up.length - 1; k >= 0; k--) {
            if (up[k][a] != up[k][b]) {
                a = up[k][a];
                b = up[k][b];
            }
        }
        return parent[a];
    }

    /** Whether {@code a} is a proper ancestor of {@code v}. */
    public boolean isAncestor(int a, int v) {
        return depth[a] < depth[v] && ancestorAtDepth(v, depth[a]) == a;
    }

    /** Edges on the tree path between {@code a} and {@code b}; {@link Integer#MAX_VALUE} in different trees. */
    public int edges(int a, int b) {
        int lca = lowestCommonAncestor(a, b);
        return lca < 0 ? Integer.MAX_VALUE : depth[a] + depth[b] - 2 * depth[lca];
    }

    /** The length of the tree path between {@code a} and {@code b}; NaN in different trees. */
    public double pathLength(int a, int b) {
        int lca = lowestCommonAncestor(a, b);
        if (lca < 0) {
            return Double.NaN;
        }
        return (rootDistance[a] - rootDistance[lca]) + (rootDistance[b] - rootDistance[lca]);
    }

    /** P_max: the longest tree path's edge count over the forest. */
    public int diameterEdges() {
        return diameterEdges;
    }

    @Override
    public String toString() {
        return "TreeDistances[" + parent.length + " vertices, diameter " + diameterEdges + ", depth "
                + Arrays.stream(depth).max().orElse(0) + "]";
    }
}
