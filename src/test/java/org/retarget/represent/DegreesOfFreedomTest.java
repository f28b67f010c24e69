package org.retarget.represent;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.retarget.bvh.SharedBvhData;
import org.retarget.skeleton.Channel;
import org.retarget.skeleton.Skeleton;

class DegreesOfFreedomTest {
    private static final List<Channel> ZYX = List.of(Channel.Z_ROTATION, Channel.Y_ROTATION, Channel.X_ROTATION);

    @Test
    void cmuCountsAreThePapers() {
        Skeleton s = SharedBvhData.motion("cmu/01_02_25frames.bvh").skeleton();
        DegreesOfFreedom literal = DegreesOfFreedom.of(s, AncestorRule.LITERAL);
        assertEquals(31, literal.joints());
        assertEquals(96, literal.x());
        assertEquals(93, literal.rho());
        assertEquals(69, literal.rhoPrime());
        assertEquals(66, literal.rhoPrimeWithRootAncestor());
        assertEquals(7, literal.jointsInR());
        assertEquals(4, literal.jointsInRWithRootAncestor());
        // walking past the zero-length LHipJoint, RHipJoint and LowerBack puts the thighs' and
        // the knees' joints and Spine1 into R: 10 joints, 3·10 + 2·21
        DegreesOfFreedom skip = DegreesOfFreedom.of(s, AncestorRule.SKIP_ZERO_LENGTH);
        assertEquals(10, skip.jointsInR());
        assertEquals(72, skip.rhoPrime());
        assertEquals(7, skip.jointsInRWithRootAncestor());
        assertEquals(69, skip.rhoPrimeWithRootAncestor());
        assertEquals(93, skip.rho());
    }

    @Test
    void aChainOfFiveJointsWithAnEndSite() {
        Skeleton.Builder b = Skeleton.builder();
        int v = b.addJoint("j0", -1, 0, 0, 0, ZYX);
        for (int k = 1; k < 5; k++) {
            v = b.addJoint("j" + k, v, 0, 1, 0, ZYX);
        }
        b.addEndSite(v, 0, 1, 0);
        DegreesOfFreedom d = DegreesOfFreedom.of(b.build(), AncestorRule.SKIP_ZERO_LENGTH);
        assertEquals(5, d.joints());
        assertEquals(15, d.rho());
        // R = {v0, j0, j1, j2}: 3·3 + 2·2
        assertEquals(3, d.jointsInR());
        assertEquals(13, d.rhoPrime());
        // v0 an ancestor: R = {v0, j0, j1}: 3·2 + 2·3
        assertEquals(12, d.rhoPrimeWithRootAncestor());
        // with the End Site as a vertex: 13 + 2
        assertEquals(15, d.rhoPrimeAllVertices());
    }
}
