package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Random;
import org.apache.commons.geometry.euclidean.threed.Vector3D;
import org.apache.commons.geometry.euclidean.threed.rotation.AxisAngleSequence;
import org.apache.commons.geometry.euclidean.threed.rotation.AxisReferenceFrame;
import org.apache.commons.geometry.euclidean.threed.rotation.AxisSequence;
import org.apache.commons.geometry.euclidean.threed.rotation.QuaternionRotation;
import org.junit.jupiter.api.Test;
import org.retarget.skeleton.Channel;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * {@link DeviationSmoothing}: off at σ = 0; a constant correction passes unchanged, in rotation space
 * even where the Euler triple of the solved rotation is another one than the transfer's (gimbal
 * lock, 2π shifts); frame-to-frame noise in the correction is removed; the source's own motion and
 * the position channels are untouched; one- and two-channel joints are smoothed angle by angle.
 */
class DeviationSmoothingTest {
    private static final int FRAMES = 60;

    /** root (position + ZXY rotation) → arm (ZYX) → hinge (one X rotation) → End Site. */
    private static Skeleton skeleton() {
        Skeleton.Builder b = Skeleton.builder();
        int root = b.addJoint("root", -1, 0, 0, 0, List.of(Channel.X_POSITION, Channel.Y_POSITION,
                Channel.Z_POSITION, Channel.Z_ROTATION, Channel.X_ROTATION, Channel.Y_ROTATION));
        int arm = b.addJoint("arm", root, 0, 1, 0, List.of(Channel.Z_ROTATION, Channel.Y_ROTATION, Channel.X_ROTATION));
        int hinge = b.addJoint("hinge", arm, 1, 0, 0, List.of(Channel.X_ROTATION));
        b.addEndSite(hinge, 0, 0, 1);
        return b.build();
    }

    /** A motion of the source's own (large, fast) angles, through the arm's gimbal lock (Y = ±π/2). */
    private static Motion transfer(Skeleton s) {
        double[] v = new double[FRAMES * s.channelCount()];
        for (int t = 0; t < FRAMES; t++) {
            int r = t * s.channelCount();
            v[r] = 0.1 * t;
            v[r + 1] = Math.sin(0.3 * t);
            v[r + 3] = 0.9 * Math.sin(0.2 * t);
            v[r + 4] = 0.05 * t;
            v[r + 6] = 2.5 * Math.sin(0.15 * t);
            v[r + 7] = Math.PI / 2 * Math.sin(0.1 * t);
            v[r + 8] = -1.2 + 0.4 * t;
            v[r + 9] = Math.cos(0.5 * t);
        }
        return Motion.ofOwned(s, 1 / 30.0, FRAMES, v);
    }

    /** {@code transfer} with every local rotation R replaced by R · D_t, and the hinge angle + h_t. */
    private static Motion corrected(Motion transfer, QuaternionRotation[] d, double[] hinge) {
        return corrected(transfer, d, hinge, false);
    }

    /** {@link #corrected(Motion, QuaternionRotation[], double[])}, or with D_t · R ({@code onParentSide}). */
    private static Motion corrected(Motion transfer, QuaternionRotation[] d, double[] hinge, boolean onParentSide) {
        Skeleton s = transfer.skeleton();
        double[] v = transfer.values();
        int c = s.channelCount();
        for (int t = 0; t < FRAMES; t++) {
            for (int[] joint : new int[][] {{3, 4, 5}, {6, 7, 8}}) {
                AxisSequence order = joint[0] == 3 ? AxisSequence.ZXY : AxisSequence.ZYX;
                QuaternionRotation r = QuaternionRotation.fromAxisAngleSequence(AxisAngleSequence.createRelative(order,
                        v[t * c + joint[0]], v[t * c + joint[1]], v[t * c + joint[2]]));
                double[] a = (onParentSide ? d[t].multiply(r) : r.multiply(d[t])).toAxisAngleSequence(
                        AxisReferenceFrame.RELATIVE, order)
                        .getAngles();
                // the same rotation through another triple: 2π shifts, or the other Tait–Bryan triple
                double[] written = switch (t % 3) {
                    case 0 -> new double[] {a[0] + 2 * Math.PI, a[1], a[2] - 2 * Math.PI};
                    case 1 -> new double[] {a[0] + Math.PI, Math.PI - a[1], a[2] + Math.PI};
                    default -> a;
                };
                for (int k = 0; k < 3; k++) {
                    v[t * c + joint[k]] = written[k];
                }
            }
            v[t * c + 9] += hinge[t];
        }
        return Motion.ofOwned(s, transfer.frameTimeSeconds(), FRAMES, v);
    }

    private static double largestPositionDifference(Motion a, Motion b) {
        double[] x = ForwardKinematics.positionsOfAllFrames(a);
        double[] y = ForwardKinematics.positionsOfAllFrames(b);
        double worst = 0;
        for (int i = 0; i < x.length; i++) {
            worst = Math.max(worst, Math.abs(x[i] - y[i]));
        }
        return worst;
    }

    @Test
    void offAtZeroAndRejectsBadSigmas() {
        Motion t = transfer(skeleton());
        assertSame(t, DeviationSmoothing.smooth(t, t, 0));
        assertThrows(IllegalArgumentException.class, () -> DeviationSmoothing.smooth(t, t, -1));
        assertThrows(IllegalArgumentException.class, () -> DeviationSmoothing.smooth(t, t, Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> DeviationSmoothing.smooth(t, t.frames(0, 10), 1));
    }

    @Test
    void noCorrectionLeavesTheAnglesBitForBit() {
        Motion t = transfer(skeleton());
        assertArrayEquals(t.values(), DeviationSmoothing.smooth(t, t, 2).values());
    }

    @Test
    void aConstantCorrectionPassesUnchangedThroughGimbalLockAndAnotherEulerTriple() {
        Motion t = transfer(skeleton());
        QuaternionRotation[] d = new QuaternionRotation[FRAMES];
        double[] hinge = new double[FRAMES];
        for (int i = 0; i < FRAMES; i++) {
            d[i] = QuaternionRotation.fromAxisAngle(Vector3D.of(1, 2, -1), 0.4);
            hinge[i] = 0.3;
        }
        Motion solved = corrected(t, d, hinge);
        Motion out = DeviationSmoothing.smooth(solved, t, 3);
        assertTrue(largestPositionDifference(solved, out) < 1e-9, "moved by " + largestPositionDifference(solved, out));
        // the angles stay next to the solved ones: no 2π jump introduced
        double[] a = solved.values();
        double[] b = out.values();
        for (int i = 0; i < a.length; i++) {
            assertTrue(Math.abs(a[i] - b[i]) < 1e-6, "column " + i % 10 + ": " + a[i] + " vs " + b[i]);
        }
    }

    /**
     * A correction of 0.4 rad fixed in the parent's frame, D · R_t, under the source's fast turns: on the
     * joint's own side it is R_t⁻¹ D R_t and turns with them, so averaged there it would move (by 0.14
     * here); averaged on the parent's side, where it is constant, it passes unchanged.
     */
    @Test
    void aLargeCorrectionFixedInTheParentsFramePassesUnchanged() {
        Motion t = transfer(skeleton());
        QuaternionRotation[] d = new QuaternionRotation[FRAMES];
        for (int i = 0; i < FRAMES; i++) {
            d[i] = QuaternionRotation.fromAxisAngle(Vector3D.of(1, 2, -1), 0.4);
        }
        Motion solved = corrected(t, d, new double[FRAMES], true);
        Motion out = DeviationSmoothing.smooth(solved, t, 1);
        assertTrue(largestPositionDifference(solved, out) < 1e-9, "moved by " + largestPositionDifference(solved, out));
    }

    /**
     * Below {@value DeviationSmoothing#SIDE_RADIANS} rad the deviation stays on the joint's own side,
     * where a correction fixed in the parent's frame turns: it is averaged there (and moves).
     */
    @Test
    void aSmallCorrectionIsAveragedOnTheJointsOwnSide() {
        Motion t = transfer(skeleton());
        QuaternionRotation[] d = new QuaternionRotation[FRAMES];
        for (int i = 0; i < FRAMES; i++) {
            d[i] = QuaternionRotation.fromAxisAngle(Vector3D.of(1, 2, -1), 0.9 * DeviationSmoothing.SIDE_RADIANS);
        }
        Motion solved = corrected(t, d, new double[FRAMES], true);
        Motion out = DeviationSmoothing.smooth(solved, t, 1);
        assertTrue(largestPositionDifference(solved, out) > 1e-3, "moved by " + largestPositionDifference(solved, out));
    }

    /**
     * A correction about a fixed axis whose angle grows linearly through a half turn (2.8 to 3.5
     * rad): its log flips from about +π u to −π u where it crosses π, and a symmetric kernel gives a
     * linear angle back unchanged away from the clip's ends only when each frame's deviation enters
     * the sums next to the smoothed frame's (else the flipped ones cancel: the transfer's rotation).
     */
    @Test
    void aCorrectionThroughAHalfTurnPassesUnchanged() {
        Motion t = transfer(skeleton());
        QuaternionRotation[] d = new QuaternionRotation[FRAMES];
        for (int i = 0; i < FRAMES; i++) {
            d[i] = QuaternionRotation.fromAxisAngle(Vector3D.of(1, 2, -1), 2.8 + 0.7 * i / (FRAMES - 1));
        }
        Motion solved = corrected(t, d, new double[FRAMES]);
        double sigma = 2;
        Motion out = DeviationSmoothing.smooth(solved, t, sigma);
        int radius = (int) Math.ceil(3 * sigma);
        Motion inner = solved.frames(radius, FRAMES - radius);
        double moved = largestPositionDifference(inner, out.frames(radius, FRAMES - radius));
        assertTrue(moved < 1e-9, "moved by " + moved);
    }

    /**
     * A correction growing as c·(t − t0)² about a fixed axis: a symmetric kernel adds exactly its
     * second moment m2 = Σ k² g(k) / Σ g(k) times c away from the clip's ends — so the rotations the
     * smoothing writes back (through another Euler triple than the solver's on most frames) are known.
     */
    @Test
    void aQuadraticCorrectionGainsTheKernelsSecondMomentThroughEveryEulerTriple() {
        double sigma = 1.5;
        int radius = (int) Math.ceil(3 * sigma);
        double sum = 0;
        double moment = 0;
        for (int k = -radius; k <= radius; k++) {
            double g = Math.exp(-k * (double) k / (2 * sigma * sigma));
            sum += g;
            moment += g * k * k;
        }
        double m2 = moment / sum;
        double c = 4e-4;
        Motion t = transfer(skeleton());
        QuaternionRotation[] d = new QuaternionRotation[FRAMES];
        QuaternionRotation[] expected = new QuaternionRotation[FRAMES];
        double[] hinge = new double[FRAMES];
        double[] expectedHinge = new double[FRAMES];
        Vector3D axis = Vector3D.of(1, -2, 0.5);
        for (int i = 0; i < FRAMES; i++) {
            double q = c * (i - 25.0) * (i - 25.0);
            d[i] = QuaternionRotation.fromAxisAngle(axis, q);
            expected[i] = QuaternionRotation.fromAxisAngle(axis, q + c * m2);
            hinge[i] = -q;
            expectedHinge[i] = -(q + c * m2);
        }
        Motion out = DeviationSmoothing.smooth(corrected(t, d, hinge), t, sigma);
        Motion want = corrected(t, expected, expectedHinge);
        double worst = largestPositionDifference(out.frames(radius, FRAMES - radius),
                want.frames(radius, FRAMES - radius));
        assertTrue(worst < 1e-9, "off by " + worst);
        // and not trivially: the smoothing did move the solved rotations
        assertTrue(largestPositionDifference(out, corrected(t, d, hinge)) > 1e-4);
    }

    @Test
    void removesFrameToFrameNoiseOfTheCorrectionButNotTheSourcesMotion() {
        Motion t = transfer(skeleton());
        QuaternionRotation[] d = new QuaternionRotation[FRAMES];
        double[] hinge = new double[FRAMES];
        for (int i = 0; i < FRAMES; i++) {
            // a steady correction plus alternating noise of 0.05 rad
            double noise = (i % 2 == 0 ? 1 : -1) * 0.05;
            d[i] = QuaternionRotation.fromAxisAngle(Vector3D.of(0, 0, 1), 0.2)
                    .multiply(QuaternionRotation.fromAxisAngle(Vector3D.of(0.3, 1, 0), noise));
            hinge[i] = 0.2 + noise;
        }
        Motion solved = corrected(t, d, hinge);
        double[] steadyD = new double[FRAMES];
        QuaternionRotation[] steady = new QuaternionRotation[FRAMES];
        for (int i = 0; i < FRAMES; i++) {
            steady[i] = QuaternionRotation.fromAxisAngle(Vector3D.of(0, 0, 1), 0.2);
            steadyD[i] = 0.2;
        }
        Motion clean = corrected(t, steady, steadyD);
        Motion out = DeviationSmoothing.smooth(solved, t, 1);
        double before = largestPositionDifference(solved.frames(5, FRAMES - 5), clean.frames(5, FRAMES - 5));
        double after = largestPositionDifference(out.frames(5, FRAMES - 5), clean.frames(5, FRAMES - 5));
        // alternating noise through a σ = 1 Gaussian keeps 1.4 % of its amplitude (plus the
        // curvature of the noise-free correction, none here)
        assertTrue(before > 0.05, "noise " + before);
        assertTrue(after < 0.05 * before, before + " -> " + after);
        // position channels copied
        for (int f = 0; f < FRAMES; f++) {
            for (int c = 0; c < 3; c++) {
                assertEquals(solved.value(f, c), out.value(f, c));
            }
        }
    }

    @Test
    void extremeButValidSigmasGiveFiniteAngles() {
        Motion t = transfer(skeleton());
        QuaternionRotation[] d = new QuaternionRotation[FRAMES];
        double[] hinge = new double[FRAMES];
        for (int i = 0; i < FRAMES; i++) {
            d[i] = QuaternionRotation.fromAxisAngle(Vector3D.of(0.3, 1, 0), 0.1 * Math.sin(i));
            hinge[i] = 0.1 * Math.cos(i);
        }
        Motion solved = corrected(t, d, hinge);
        // σ so small that 2σ² underflows to 0: the kernel is g(0) alone, the solved angles stay
        assertArrayEquals(solved.values(), DeviationSmoothing.smooth(solved, t, 1e-200).values(), 1e-12);
        // σ far beyond the clip: the kernel is flat over all its frames (not an array of 3σ entries)
        Motion flat = DeviationSmoothing.smooth(solved, t, 1e12);
        Motion wide = DeviationSmoothing.smooth(solved, t, 1e5);
        assertArrayEquals(wide.values(), flat.values(), 1e-6);
    }

    @Test
    void nearestTripleIsTheSameRotationClosestToTheReference() {
        Random random = new Random(3);
        for (AxisSequence order : new AxisSequence[] {AxisSequence.XYZ, AxisSequence.XZY, AxisSequence.YXZ,
            AxisSequence.YZX, AxisSequence.ZXY, AxisSequence.ZYX}) {
            for (int i = 0; i < 200; i++) {
                double[] reference = {random.nextGaussian() * 3, random.nextGaussian(), random.nextGaussian() * 3};
                QuaternionRotation q = QuaternionRotation.fromAxisAngleSequence(AxisAngleSequence.createRelative(order,
                        reference[0] + 0.01, reference[1] - 0.01, reference[2] + 0.01));
                double[] angles = q.toAxisAngleSequence(
                        AxisReferenceFrame.RELATIVE, order)
                        .getAngles();
                double[] nearest = DeviationSmoothing.nearestTriple(angles, reference);
                QuaternionRotation back = QuaternionRotation.fromAxisAngleSequence(AxisAngleSequence.createRelative(
                        order, nearest[0], nearest[1], nearest[2]));
                for (Vector3D v : new Vector3D[] {Vector3D.of(1, 0, 0), Vector3D.of(0, 1, 0), Vector3D.of(0, 0, 1)}) {
                    assertTrue(back.apply(v).distance(q.apply(v)) < 1e-9, order + " " + i);
                }
                for (int k = 0; k < 3; k++) {
                    // the triple near the reference is the one we perturbed (|middle| < π/2 unless near lock)
                    if (Math.abs(Math.cos(reference[1])) > 0.1) {
                        assertEquals(0.01 * (k == 1 ? -1 : 1), nearest[k] - reference[k], 1e-6, order + " " + i);
                    }
                }
            }
        }
    }

    @Test
    void eulerQuaternionIsCommonsGeometrysRelativeSequence() {
        Random random = new Random(11);
        for (AxisSequence order : new AxisSequence[] {AxisSequence.XYZ, AxisSequence.XZY, AxisSequence.YXZ,
            AxisSequence.YZX, AxisSequence.ZXY, AxisSequence.ZYX}) {
            int[] axes = new int[3];
            for (int k = 0; k < 3; k++) {
                axes[k] = order.name().charAt(k) - 'X';
            }
            for (int i = 0; i < 100; i++) {
                double[] row = {random.nextGaussian(), 4 * random.nextGaussian(), 2 * random.nextGaussian(),
                    random.nextGaussian()};
                double[] q = new double[4];
                DeviationSmoothing.eulerQuaternion(row, 1, new int[] {0, 1, 2}, axes, q);
                var expected = QuaternionRotation.fromAxisAngleSequence(AxisAngleSequence.createRelative(order,
                        row[1], row[2], row[3])).getQuaternion();
                double sign = Math.signum(q[0] * expected.getW() + q[1] * expected.getX() + q[2] * expected.getY()
                        + q[3] * expected.getZ());
                assertEquals(expected.getW(), sign * q[0], 1e-12, order + " " + i);
                assertEquals(expected.getX(), sign * q[1], 1e-12, order + " " + i);
                assertEquals(expected.getY(), sign * q[2], 1e-12, order + " " + i);
                assertEquals(expected.getZ(), sign * q[3], 1e-12, order + " " + i);
            }
        }
    }

    @Test
    void taitBryanAnglesGiveTheQuaternionsRotationInEveryOrder() {
        Random random = new Random(11);
        for (AxisSequence order : List.of(AxisSequence.XYZ, AxisSequence.XZY, AxisSequence.YXZ, AxisSequence.YZX,
                AxisSequence.ZXY, AxisSequence.ZYX)) {
            int[] axes = new int[3];
            for (int k = 0; k < 3; k++) {
                axes[k] = order.name().charAt(k) - 'X';
            }
            for (int n = 0; n < 2000; n++) {
                double[] triple = {random.nextGaussian() * 2, random.nextGaussian(), random.nextGaussian() * 2};
                if (n % 10 == 0) {
                    // at and next to gimbal lock, both ways
                    triple[1] = (n % 20 == 0 ? 1 : -1) * (Math.PI / 2 - (n % 30 == 0 ? 0 : 1e-11 * n));
                }
                double[] q = new double[4];
                DeviationSmoothing.eulerQuaternion(triple, 0, new int[] {0, 1, 2}, axes, q);
                double[] angles = DeviationSmoothing.taitBryanAngles(q, axes);
                assertTrue(Math.abs(angles[1]) <= Math.PI / 2, order + " " + angles[1]);
                double[] back = new double[4];
                DeviationSmoothing.eulerQuaternion(angles, 0, new int[] {0, 1, 2}, axes, back);
                double dot = Math.abs(q[0] * back[0] + q[1] * back[1] + q[2] * back[2] + q[3] * back[3]);
                assertEquals(1, dot, 1e-12, order + " " + java.util.Arrays.toString(triple));
                // Commons Geometry's triple away from gimbal lock: the same, to rounding
                if (Math.abs(Math.abs(triple[1]) - Math.PI / 2) > 1e-3) {
                    double[] commons = QuaternionRotation.of(q[0], q[1], q[2], q[3])
                            .toAxisAngleSequence(AxisReferenceFrame.RELATIVE, order).getAngles();
                    assertArrayEquals(commons, angles, 1e-12, order + " " + java.util.Arrays.toString(triple));
                }
            }
        }
    }
}
