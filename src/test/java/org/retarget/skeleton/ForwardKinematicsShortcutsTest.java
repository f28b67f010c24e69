package org.retarget.skeleton;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.retarget.bvh.SharedBvhData;

/**
 * The shortcuts of {@link ForwardKinematics} give {@link ForwardKinematics#compute}'s result bit for
 * bit on a real clip: a few changed channels ({@code computeChanged}), another skeleton's rotations
 * ({@code computeWithRotationsOf}), the paths to some vertices ({@code compute(row, path)}).
 */
class ForwardKinematicsShortcutsTest {

    @Test
    void theShortcutsGiveTheFullComputationBitForBit() {
        Motion m = SharedBvhData.motion("cmu/05_20.bvh");
        Skeleton s = m.skeleton();
        Skeleton longer = Morphology.identity(s).scaled(List.of(MorphologySpec.parse("legs=0.8"),
                MorphologySpec.parse("shoulders=1.3"))).target();
        ForwardKinematics full = new ForwardKinematics(longer);
        ForwardKinematics changed = new ForwardKinematics(longer);
        ForwardKinematics shared = new ForwardKinematics(longer);
        ForwardKinematics sourceFk = new ForwardKinematics(s);
        ForwardKinematics partial = new ForwardKinematics(s);
        int hand = s.indexOf("LeftHand");
        int foot = s.indexOf("RightFoot");
        int[] path = ForwardKinematics.pathsTo(s, hand, foot);
        for (int t = 0; t < m.frameCount(); t += 97) {
            double[] row = m.frame(t);
            // the left arm's channels moved, the rest as in row
            double[] moved = row.clone();
            for (int c = s.channelStart(hand - 2); c < s.channelStart(hand) + s.channelCount(hand); c++) {
                moved[c] += 0.1 * (c % 3 - 1);
            }
            changed.compute(row);
            assertArrayEquals(full.compute(moved).positions(), changed.computeChanged(moved, row).positions(), "frame " + t);
            assertArrayEquals(full.rotations(), changed.rotations());
            sourceFk.compute(row);
            assertArrayEquals(full.compute(row).positions(), shared.computeWithRotationsOf(row, sourceFk, row).positions());
            assertArrayEquals(full.rotations(), shared.rotations());
            // another row's rotations are not taken
            assertArrayEquals(full.compute(moved).positions(), shared.computeWithRotationsOf(moved, sourceFk, row).positions());
            double[] all = sourceFk.positions();
            double[] some = partial.compute(row, path).positions();
            for (int v : path) {
                for (int a = 0; a < 3; a++) {
                    assertEquals(all[3 * v + a], some[3 * v + a], 0.0, s.name(v));
                }
            }
        }
        assertEquals(0, path[0]);
    }
}
