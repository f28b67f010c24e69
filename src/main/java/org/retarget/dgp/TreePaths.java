package org.retarget.dgp;

import java.util.Arrays;
import java.util.List;
import org.jgrapht.Graph;
import org.jgrapht.GraphPath;
import org.jgrapht.alg.shortestpath.BFSShortestPath;
import org.jgrapht.graph.DefaultEdge;
import org.jgrapht.graph.SimpleGraph;
import org.retarget.skeleton.Skeleton;

/**
 * The tree paths of a skeleton's anatomy G (Section IV): for every pair of distinct vertices
 * {@code u < v} in one tree, the unique path P_uv = {w_1 = u, …, w_k = v}, its vertex count |P_uv|
 * and its weight
 * <pre>
 *   τ_uv = Σ_{i=1}^{|P_uv|−1} ‖χ(w_i → w_{i+1})‖,
 * </pre>
 * the sum of the bone lengths along it (the paper prints ‖χ(w_i) − χ(w_{i+1})‖, a typo: χ is an
 * offset relative to the parent, so the bone between w_i and w_{i+1} is the OFFSET of whichever of
 * the two is the child). The paths come from a JGraphT graph of the skeleton (breadth-first, i.e.
 * "shortest" in edges as the paper says; in a tree they are unique), so they do not depend on the
 * bone lengths and serve the source morphology χ (τ) and the target χ̂ (τ̂) alike.
 *
 * <p>Pairs are enumerated in the order (0,1), (0,2), …, (0,n−1), (1,2), …; pairs in different
 * trees of a forest have no path and are left out. Immutable.
 */
public final class TreePaths {
    private final int vertexCount;
    private final int[] parents;
    private final int[] pairA;
    private final int[] pairB;
    /** The vertices of every path, concatenated; path e is {@code pathVertices[pathStart[e] .. pathStart[e+1])}. */
    private final int[] pathStart;
    private final int[] pathVertices;
    private final int diameterEdges;

    private TreePaths(int vertexCount, int[] parents, int[] pairA, int[] pairB, int[] pathStart, int[] pathVertices,
            int diameterEdges) {
        this.vertexCount = vertexCount;
        this.parents = parents;
        this.pairA = pairA;
        this.pairB = pairB;
        this.pathStart = pathStart;
        this.pathVertices = pathVertices;
        this.diameterEdges = diameterEdges;
    }

    /** The JGraphT graph of the skeleton: vertex {@code v} joined to {@code parent(v)}. */
    public static Graph<Integer, DefaultEdge> graphOf(Skeleton skeleton) {
        Graph<Integer, DefaultEdge> g = new SimpleGraph<>(DefaultEdge.class);
        for (int v = 0; v < skeleton.vertexCount(); v++) {
            g.addVertex(v);
            if (skeleton.parent(v) >= 0) {
                g.addEdge(skeleton.parent(v), v);
            }
        }
        return g;
    }

    /** All tree paths of {@code skeleton}. */
    public static TreePaths of(Skeleton skeleton) {
        int n = skeleton.vertexCount();
        Graph<Integer, DefaultEdge> graph = graphOf(skeleton);
        BFSShortestPath<Integer, DefaultEdge> bfs = new BFSShortestPath<>(graph);
        int maxPairs = n * (n - 1) / 2;
        int[] a = new int[maxPairs];
        int[] b = new int[maxPairs];
        int[] start = new int[maxPairs + 1];
        int[] vertices = new int[maxPairs * Math.max(2, Math.min(n, 64))];
        int pairs = 0;
        int used = 0;
        int diameter = 0;
        for (int u = 0; u < n; u++) {
            var fromU = bfs.getPaths(u);
            for (int v = u + 1; v < n; v++) {
                GraphPath<Integer, DefaultEdge> path = fromU.getPath(v);
                if (path == null) {
                    continue; // another tree of the forest
                }
                List<Integer> list = path.getVertexList();
                if (used + list.size() > vertices.length) {
                    vertices = Arrays.copyOf(vertices, 2 * (used + list.size()));
                }
                for (int w : list) {
                    vertices[used++] = w;
                }
                a[pairs] = u;
                b[pairs] = v;
                pairs++;
                start[pairs] = used;
                diameter = Math.max(diameter, list.size() - 1);
            }
        }
        int[] parents = new int[n];
        for (int v = 0; v < n; v++) {
            parents[v] = skeleton.parent(v);
        }
        return new TreePaths(n, parents, Arrays.copyOf(a, pairs), Arrays.copyOf(b, pairs),
                Arrays.copyOf(start, pairs + 1), Arrays.copyOf(vertices, used), diameter);
    }

    public int vertexCount() {
        return vertexCount;
    }

    /** Number of vertex pairs joined by a path. */
    public int pairCount() {
        return pairA.length;
    }

    /** First vertex u of pair {@code e} (u < v). */
    public int a(int e) {
        return pairA[e];
    }

    /** Second vertex v of pair {@code e}. */
    public int b(int e) {
        return pairB[e];
    }

    /** |P_uv|: the number of vertices on the path of pair {@code e} (2 for a bone). */
    public int pathVertexCount(int e) {
        return pathStart[e + 1] - pathStart[e];
    }

    /** Vertex {@code i} (0 = u) of the path of pair {@code e}. */
    public int pathVertex(int e, int i) {
        return pathVertices[pathStart[e] + i];
    }

    /** P_max: the diameter of G in edges (the longest path's edge count). */
    public int diameterEdges() {
        return diameterEdges;
    }

    /** Whether pair {@code e} is a bone: one vertex is the other's parent. */
    public boolean isBone(int e) {
        return pathVertexCount(e) == 2;
    }

    /**
     * τ_uv of pair {@code e} under the bone lengths {@code boneLength[v]} (the length of the OFFSET
     * of v, i.e. of the bone from parent(v) to v).
     */
    public double weight(int e, double[] boneLength) {
        double sum = 0;
        for (int i = pathStart[e]; i < pathStart[e + 1] - 1; i++) {
            int w = pathVertices[i];
            int next = pathVertices[i + 1];
            sum += parents[next] == w ? boneLength[next] : boneLength[w];
        }
        return sum;
    }

    /**
     * The bone lengths ‖χ(v)‖ of every vertex of {@code skeleton}, indexed by the child vertex; 0 for
     * a root, whose OFFSET is a placement, not a bone.
     */
    public static double[] boneLengths(Skeleton skeleton) {
        double[] lengths = new double[skeleton.vertexCount()];
        for (int v = 0; v < lengths.length; v++) {
            lengths[v] = skeleton.parent(v) < 0 ? 0 : skeleton.boneLength(v);
        }
        return lengths;
    }
}
