package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.retarget.bvh.BvhFormatException;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.SharedBvhData;
import org.retarget.skeleton.Channel;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

class TwistToTransferTest {
    /**
     * On a real rig's frames with every free angle moved at random by up to 1 rad: the turns leave
     * every vertex where it was (to 1e-9 of the height), bring each turned joint's world rotation no
     * further from the transfer's, and a second pass changes nothing.
     */
    @Test
    void theTurnsKeepEveryVertexAndComeNearerTheTransfer() {
        EditedClip clip = EditedClip.of("other/misc/woosubwon_Coda03_center_root.bvh", "arms=1.2");
        Motion m = clip.motion();
        Skeleton t = clip.target();
        Motion transfer = clip.transfer();
        int[] columns = clip.columns();
        boolean[] pinned = clip.pinned();
        TwistToTransfer twist = TwistToTransfer.of(t, columns, pinned);
        assertNotNull(twist, "an arm edit frees shoulders and elbows");
        ForwardKinematics before = new ForwardKinematics(t);
        ForwardKinematics after = new ForwardKinematics(t);
        ForwardKinematics reference = new ForwardKinematics(t);
        Random random = new Random(15);
        int nearer = 0;
        for (int f = 0; f < m.frameCount(); f += 97) {
            double[] transferRow = transfer.frame(f);
            double[] row = transferRow.clone();
            for (int j = 0; j < columns.length; j++) {
                if (!pinned[j]) {
                    row[columns[j]] += random.nextDouble(-1, 1);
                }
            }
            double[] turned = row.clone();
            twist.apply(turned, transferRow);
            double[] x = before.compute(row).positions();
            double[] y = after.compute(turned).positions();
            for (int i = 0; i < x.length; i++) {
                assertEquals(x[i], y[i], 1e-9 * t.height(), "frame " + f + " coordinate " + i);
            }
            reference.compute(transferRow);
            double distanceBefore = 0;
            double distanceAfter = 0;
            for (int v = 0; v < t.vertexCount(); v++) {
                distanceBefore += angle(before.rotations(), reference.rotations(), v);
                distanceAfter += angle(after.rotations(), reference.rotations(), v);
            }
            assertTrue(distanceAfter <= distanceBefore + 1e-9, "frame " + f + ": " + distanceAfter + " against " + distanceBefore);
            nearer += distanceAfter < distanceBefore - 1e-3 ? 1 : 0;
            double[] again = turned.clone();
            twist.apply(again, transferRow);
            for (int c = 0; c < again.length; c++) {
                assertEquals(turned[c], again[c], 1e-9, "frame " + f + " column " + c + " after a second pass");
            }
        }
        assertTrue(nearer > 0, "some frame came nearer the transfer");
    }

    /**
     * On every shared rig that reads, and on a rig with a joint of no channels between two bones,
     * every channel a variable and rows at random (±2 rad): the turns leave every vertex where it
     * was, to 1e-9 of the height.
     */
    @Test
    void theTurnsKeepEveryVertexOnEveryRig() {
        List<Skeleton> rigs = new ArrayList<>();
        for (Path file : SharedBvhData.files("cmu", "other")) {
            try {
                rigs.add(BvhReader.readSkeleton(file));
            } catch (BvhFormatException e) {
                // a rig that does not read has nothing to turn
            }
        }
        rigs.add(elbowFixedHand());
        Random random = new Random(15);
        int turning = 0;
        for (Skeleton t : rigs) {
            int[] columns = new int[t.channelCount()];
            for (int c = 0; c < columns.length; c++) {
                columns[c] = c;
            }
            TwistToTransfer twist = TwistToTransfer.of(t, columns, new boolean[columns.length]);
            if (twist == null) {
                continue;
            }
            turning++;
            ForwardKinematics before = new ForwardKinematics(t);
            ForwardKinematics after = new ForwardKinematics(t);
            for (int f = 0; f < 3; f++) {
                double[] row = new double[columns.length];
                double[] transferRow = new double[columns.length];
                for (int c = 0; c < columns.length; c++) {
                    row[c] = random.nextDouble(-2, 2);
                    transferRow[c] = random.nextDouble(-2, 2);
                }
                double[] turned = row.clone();
                twist.apply(turned, transferRow);
                double[] x = before.compute(row).positions();
                double[] y = after.compute(turned).positions();
                for (int i = 0; i < x.length; i++) {
                    assertEquals(x[i], y[i], 1e-9 * t.height(), t + " coordinate " + i);
                }
            }
        }
        assertTrue(turning > rigs.size() / 2, turning + " of " + rigs.size() + " rigs have a joint to turn");
    }

    /** Hips → Elbow → Fixed (no channels, a bone on from the elbow's) → Hand → End Site. */
    private static Skeleton elbowFixedHand() {
        List<Channel> zxy = List.of(Channel.Z_ROTATION, Channel.X_ROTATION, Channel.Y_ROTATION);
        Skeleton.Builder b = Skeleton.builder();
        int hips = b.addJoint("Hips", -1, 0, 0, 0, List.of(Channel.X_POSITION, Channel.Y_POSITION, Channel.Z_POSITION,
                Channel.Z_ROTATION, Channel.X_ROTATION, Channel.Y_ROTATION));
        int elbow = b.addJoint("Elbow", hips, 0, 10, 0, zxy);
        int fixed = b.addJoint("Fixed", elbow, 0, 10, 0, List.of());
        int hand = b.addJoint("Hand", fixed, 5, 3, 0, zxy);
        b.addEndSite(hand, 0, 4, 0);
        return b.build();
    }

    /** The angle between two world rotations (row-major, nine per vertex) of vertex v. */
    private static double angle(double[] a, double[] b, int v) {
        double trace = 0;
        for (int i = 0; i < 3; i++) {
            for (int k = 0; k < 3; k++) {
                trace += a[9 * v + 3 * k + i] * b[9 * v + 3 * k + i];
            }
        }
        return Math.acos(Math.max(-1, Math.min(1, (trace - 1) / 2)));
    }
}
