package org.retarget.dgp;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.retarget.skeleton.Skeleton;

class TreePathsTest {

    private static int pair(TreePaths p, int u, int v) {
        for (int e = 0; e < p.pairCount(); e++) {
            if (p.a(e) == u && p.b(e) == v) {
                return e;
            }
        }
        throw new AssertionError("no pair " + u + "," + v);
    }

    @Test
    void pathsCountVerticesAndWeighBones() {
        Skeleton s = SmallSkeletons.body();
        TreePaths p = TreePaths.of(s);
        assertEquals(11, p.vertexCount());
        assertEquals(55, p.pairCount());
        double[] lengths = TreePaths.boneLengths(s);
        // head end (3) to left hand end (5): 3-2-1-4-5
        int e = pair(p, 3, 5);
        assertEquals(5, p.pathVertexCount(e));
        assertEquals(0.5 + 1 + 1 + 1, p.weight(e, lengths), 1e-15);
        assertEquals(3, p.pathVertex(e, 0));
        assertEquals(1, p.pathVertex(e, 2));
        assertEquals(5, p.pathVertex(e, 4));
        // left hand end (5) to foot end (10): 5-4-1-0-8-9-10, crossing the zero-length hip
        int f = pair(p, 5, 10);
        assertEquals(7, p.pathVertexCount(f));
        assertEquals(1 + 1 + 2 + 0 + 2 + 1, p.weight(f, lengths), 1e-15);
        assertEquals(6, p.diameterEdges());
        assertTrue(p.isBone(pair(p, 0, 1)));
        assertFalse(p.isBone(pair(p, 0, 2)));
        // the zero-length bone has weight 0
        assertEquals(0, p.weight(pair(p, 0, 8), lengths));
    }

    @Test
    void targetWeightsUseTheSamePaths() {
        Skeleton s = SmallSkeletons.body();
        TreePaths p = TreePaths.of(s);
        double[] scaled = TreePaths.boneLengths(SmallSkeletons.scaled(s, 1.5));
        double[] lengths = TreePaths.boneLengths(s);
        for (int e = 0; e < p.pairCount(); e++) {
            assertEquals(1.5 * p.weight(e, lengths), p.weight(e, scaled), 1e-12);
        }
    }

    @Test
    void cmuSkeletonHas38VerticesAnd703Pairs() {
        Skeleton s = SmallSkeletons.real("cmu/01_03.bvh").skeleton();
        TreePaths p = TreePaths.of(s);
        assertEquals(38, p.vertexCount());
        assertEquals(38 * 37 / 2, p.pairCount());
        for (int e = 0; e < p.pairCount(); e++) {
            assertEquals(p.a(e), p.pathVertex(e, 0));
            assertEquals(p.b(e), p.pathVertex(e, p.pathVertexCount(e) - 1));
            assertTrue(p.pathVertexCount(e) - 1 <= p.diameterEdges());
        }
    }
}
