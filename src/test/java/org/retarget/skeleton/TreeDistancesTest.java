package org.retarget.skeleton;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Random;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import org.jgrapht.Graph;
import org.jgrapht.GraphPath;
import org.jgrapht.alg.shortestpath.BFSShortestPath;
import org.jgrapht.graph.DefaultEdge;
import org.jgrapht.graph.SimpleGraph;
import org.junit.jupiter.api.Test;

/** {@link TreeDistances} against breadth-first paths in a JGraphT graph of the same forest. */
class TreeDistancesTest {

    /** A random forest: each vertex's parent a random earlier vertex, or none (a new root) now and then. */
    private static int[] randomForest(int n, Random random, double newRootChance) {
        int[] parents = new int[n];
        for (int v = 0; v < n; v++) {
            parents[v] = v == 0 || random.nextDouble() < newRootChance ? -1
                    : random.nextDouble() < 0.7 ? v - 1 : random.nextInt(v);
        }
        return parents;
    }

    private static Graph<Integer, DefaultEdge> graph(int[] parents) {
        Graph<Integer, DefaultEdge> g = new SimpleGraph<>(DefaultEdge.class);
        for (int v = 0; v < parents.length; v++) {
            g.addVertex(v);
            if (parents[v] >= 0) {
                g.addEdge(parents[v], v);
            }
        }
        return g;
    }

    @Property(tries = 200)
    void everyPairAgreesWithBreadthFirstPaths(@ForAll @IntRange(min = 1, max = 60) int n, @ForAll long seed) {
        Random random = new Random(seed);
        int[] parents = randomForest(n, random, 0.05);
        double[] lengths = new double[n];
        for (int v = 0; v < n; v++) {
            // some zero-length edges, as BVH rigs have
            lengths[v] = random.nextDouble() < 0.2 ? 0 : random.nextDouble() * 10;
        }
        TreeDistances tree = TreeDistances.of(parents, lengths);
        Graph<Integer, DefaultEdge> g = graph(parents);
        BFSShortestPath<Integer, DefaultEdge> bfs = new BFSShortestPath<>(g);
        int diameter = 0;
        for (int u = 0; u < n; u++) {
            var fromU = bfs.getPaths(u);
            // depth: the path to the vertex's root (the one vertex without parent on the path)
            for (int v = 0; v < n; v++) {
                GraphPath<Integer, DefaultEdge> path = fromU.getPath(v);
                if (path == null) {
                    assertEquals(-1, tree.lowestCommonAncestor(u, v));
                    assertEquals(Integer.MAX_VALUE, tree.edges(u, v));
                    assertTrue(Double.isNaN(tree.pathLength(u, v)));
                    continue;
                }
                List<Integer> vertices = path.getVertexList();
                double length = 0;
                for (int i = 0; i + 1 < vertices.size(); i++) {
                    int w = vertices.get(i);
                    int next = vertices.get(i + 1);
                    length += lengths[parents[next] == w ? next : w];
                }
                // the path's topmost vertex: the one whose parent is not on the path
                int top = -1;
                for (int w : vertices) {
                    if (parents[w] < 0 || !vertices.contains(parents[w])) {
                        top = w;
                    }
                }
                assertEquals(top, tree.lowestCommonAncestor(u, v), "lca of " + u + ", " + v);
                assertEquals(vertices.size() - 1, tree.edges(u, v));
                assertEquals(length, tree.pathLength(u, v), 1e-12 * (1 + length));
                assertEquals(u != v && vertices.contains(u) && top == u, tree.isAncestor(u, v));
                diameter = Math.max(diameter, vertices.size() - 1);
            }
            int root = u;
            while (parents[root] >= 0) {
                root = parents[root];
            }
            assertEquals(root, tree.root(u));
            assertEquals(fromU.getPath(root).getLength(), tree.depth(u));
            assertEquals(tree.pathLength(u, tree.root(u)), tree.rootDistance(u), 1e-12);
        }
        assertEquals(diameter, tree.diameterEdges());
    }

    @Test
    void zeroLengthPathsAreExactlyZero() {
        // 0 - 1 (length 3) - 2 (0) - 3 (0), 2 - 4 (0): 3 and 4 are joined by zero-length edges only
        TreeDistances tree = TreeDistances.of(new int[] {-1, 0, 1, 2, 2}, new double[] {0, 3, 0, 0, 0});
        assertEquals(0.0, tree.pathLength(3, 4));
        assertEquals(3.0, tree.pathLength(0, 4));
        assertEquals(2, tree.edges(3, 4));
    }

    @Test
    void otherLengthsKeepTheTopology() {
        int[] parents = randomForest(40, new Random(3), 0);
        double[] ones = new double[40];
        java.util.Arrays.fill(ones, 1);
        TreeDistances counted = TreeDistances.of(parents, new double[40]).withLengths(ones);
        for (int u = 0; u < 40; u++) {
            for (int v = 0; v < 40; v++) {
                assertEquals(counted.edges(u, v), counted.pathLength(u, v), 0);
            }
        }
    }

    @Test
    void aMillionVertexChainInLogarithmicSteps() {
        int n = 1_000_000;
        int[] parents = new int[n];
        for (int v = 0; v < n; v++) {
            parents[v] = v - 1;
        }
        TreeDistances tree = TreeDistances.of(parents, new double[n]);
        assertEquals(n - 1, tree.diameterEdges());
        assertEquals(500_000, tree.lowestCommonAncestor(500_000, n - 1));
        assertEquals(n - 1 - 17, tree.edges(17, n - 1));
    }

    @Test
    void skeletonTreeWeighsBones() {
        Skeleton s = LargeRigs.humanoid(30, 5);
        TreeDistances tree = TreeDistances.of(s);
        int hand = s.indexOf("LeftHand");
        int foot = s.indexOf("RightFoot");
        int hips = s.indexOf("Hips");
        assertEquals(hips, tree.lowestCommonAncestor(hand, foot));
        assertEquals(s.pathLengthDown(hips, hand) + s.pathLengthDown(hips, foot), tree.pathLength(hand, foot), 1e-12);
        assertEquals(s.pathLengthDown(hips, hand), tree.rootDistance(hand), 1e-12);
    }
}
