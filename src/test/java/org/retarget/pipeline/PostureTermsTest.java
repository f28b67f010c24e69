package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.retarget.bvh.SharedBvhData;
import org.retarget.dgp.FrameInstance;
import org.retarget.skeleton.Channel;
import org.retarget.skeleton.Skeleton;

class PostureTermsTest {
    private static final List<Channel> ROT = List.of(Channel.Z_ROTATION, Channel.X_ROTATION, Channel.Y_ROTATION);

    @Test
    void oneAnchorPerNonRootVertexAtItsTransferPositionAfterTheFramesOwnTerms() {
        Skeleton.Builder b = Skeleton.builder();
        int root = b.addJoint("Root", -1, 0, 0, 0, ROT);
        int mid = b.addJoint("Mid", root, 0, 2, 0, ROT);
        b.addEndSite(mid, 0, 3, 0);
        Skeleton s = b.build();
        // the frame's own terms: one pair and one inter-frame anchor on vertex 2
        FrameInstance terms = new FrameInstance(new int[] {0}, new int[] {2}, new double[] {5}, new double[] {1},
                new int[] {2}, new double[] {9, 9, 9}, new double[] {0}, new double[] {41});
        double[] transfer = {0, 0, 0, 0, 2, 0, 0, 5, 0};
        FrameInstance with = PostureTerms.of(s, new int[] {0, 1, 2}, 1.5, 10).addTo(terms, transfer);
        assertArrayEquals(new int[] {2, 1, 2}, with.anchorVertex());
        assertArrayEquals(new double[] {9, 9, 9, 0, 2, 0, 0, 5, 0}, with.anchorPosition());
        assertArrayEquals(new double[] {0, 0, 0}, with.anchorTarget());
        // no arm on this rig: every vertex is of the trunk
        assertArrayEquals(new double[] {41, 15, 15}, with.anchorPriority());
        assertSame(terms.pairTarget(), with.pairTarget(), "the pairs are not touched");
        assertEquals(1, terms.anchorCount(), "the frame's own terms are not changed");
    }

    @Test
    void noAnchorsNoNewInstance() {
        FrameInstance terms = new FrameInstance(new int[0], new int[0], new double[0], new double[0], new int[0],
                new double[0], new double[0], new double[0]);
        assertSame(terms, terms.withAnchorsAt(0, new int[0], new double[0], new double[0]));
    }

    @Test
    void withTheEditsReachTheArmsWeighTheirWeightTheRestTenTimesIt() {
        Skeleton s = SharedBvhData.motion("cmu/05_20.bvh").skeleton();
        int[] all = new int[s.vertexCount()];
        for (int v = 0; v < all.length; v++) {
            all[v] = v;
        }
        FrameInstance none = new FrameInstance(new int[0], new int[0], new double[0], new double[0], new int[0],
                new double[0], new double[0], new double[0]);
        FrameInstance with = PostureTerms.of(s, all, 2, PostureTerms.TRUNK_FACTOR).addTo(none, new double[3 * s.vertexCount()]);
        for (int i = 0; i < with.anchorCount(); i++) {
            int v = with.anchorVertex()[i];
            boolean arm = false;
            for (int a = v; a >= 0; a = s.parent(a)) {
                arm |= s.name(a).equals("LeftShoulder") || s.name(a).equals("RightShoulder");
            }
            assertEquals(arm ? 2 : 20, with.anchorPriority()[i], s.name(v));
        }
        assertEquals(s.vertexCount() - 1, with.anchorCount(), "every vertex but the root");
    }
}
