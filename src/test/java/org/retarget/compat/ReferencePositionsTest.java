package org.retarget.compat;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.retarget.bvh.BvhReader;
import org.retarget.skeleton.Channel;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * The reference side of {@code scripts/check-loaders} (the loaders themselves are not run by the
 * test suite: they need the package registries): loader-style names, sample frames and the
 * "adding" reading of position channels used to explain three.js.
 */
class ReferencePositionsTest {
    @Test
    void endSitesAreNamedAfterTheirParentAndNumberedWhenSeveral() {
        Skeleton.Builder b = Skeleton.builder();
        int hips = b.addJoint("Hips", -1, 0, 0, 0, List.of(Channel.X_POSITION, Channel.Y_POSITION,
                Channel.Z_POSITION, Channel.Z_ROTATION, Channel.X_ROTATION, Channel.Y_ROTATION));
        b.addEndSite(hips, 0, 1, 0);
        int leg = b.addJoint("Leg", hips, 1, 0, 0, List.of(Channel.Z_ROTATION));
        b.addEndSite(leg, 0, -1, 0);
        b.addEndSite(hips, 0, 2, 0);
        String[] names = ReferencePositions.loaderNames(b.build());
        assertArrayEquals(new String[] {"Hips", "Hips/End", "Leg", "Leg/End", "Hips/End#1"}, names);
    }

    @Test
    void sampleFramesAreDistinctAndInRange() {
        assertArrayEquals(new int[] {0}, ReferencePositions.sampleFrames(1));
        assertArrayEquals(new int[] {0, 1}, ReferencePositions.sampleFrames(2));
        assertArrayEquals(new int[] {0, 1, 24, 49, 74, 99}, ReferencePositions.sampleFrames(100));
    }

    @Test
    void addingReadingPutsAPositionChannelOnTopOfTheOffset() {
        String text = """
                HIERARCHY
                ROOT Hips
                {
                \tOFFSET 0 0 0
                \tCHANNELS 3 Xposition Yposition Zposition
                \tJOINT Spine
                \t{
                \t\tOFFSET 0 10 0
                \t\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
                \t\tEnd Site
                \t\t{
                \t\t\tOFFSET 0 5 0
                \t\t}
                \t}
                }
                MOTION
                Frames: 1
                Frame Time: 0.1
                1 2 3 0 10 0 90 0 0
                """;
        Motion m = BvhReader.parse("t.bvh", text).motion();
        Skeleton s = m.skeleton();
        ForwardKinematics fk = new ForwardKinematics(s);
        double[] row = m.frame(0);
        // replacing: Spine at root + (0, 10, 0); Zrotation 90 turns its End Site (0, 5, 0) to (-5, 0, 0)
        assertArrayEquals(new double[] {1, 2, 3, 1, 12, 3, -4, 12, 3}, fk.compute(row).positions(), 1e-12);
        // adding (three.js): Spine at root + OFFSET + channels = root + (0, 20, 0)
        assertArrayEquals(new double[] {1, 2, 3, 1, 22, 3, -4, 22, 3},
                fk.compute(ReferencePositions.addingRow(s, row)).positions(), 1e-12);
    }
}
