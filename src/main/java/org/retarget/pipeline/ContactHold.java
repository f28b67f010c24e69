package org.retarget.pipeline;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.retarget.skeleton.BodyMap;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * The chest held where the hands are close, on an edit whose transfer keeps the contacts (not in
 * the paper). On a trunk edit the limbs' tops are world-held ({@link EditReach}), so the hands and
 * the head keep the source's world directions and only ride on the trunk; when no bone between the
 * tops' lowest common ancestor A and the tops is edited, the transfer keeps every hand–hand and
 * hand–head distance exactly, and only the free joints from A up to the tops (the <em>chest
 * joints</em>: on CMU Spine1) can change them, by turning the vector between the tops. So on frame
 * t each chest joint j is given the world rotation
 * <pre>  Q_j(t) = slerp(R_j, R̃_j, h_t),</pre>
 * R_j its world rotation as solved, R̃_j the transfer's, h_t ∈ [0, 1] the contact fraction: c(d)
 * ({@link ContactTerms#closeness(double, double)}: 1 within Δ, 0 from 1.5 Δ) of the closest pair
 * between two contact parts (a hand and the other hand or the head; {@link ContactTerms#parts}) at
 * each frame of the source, its maximum over ±R frames blurred by a Gaussian of σ = W/2 and radius
 * R = ⌈3σ⌉ (W = {@value ContactTerms#WINDOW_SECONDS} s in frames). The envelope is as wide as the
 * blur, so h_t = 1 exactly wherever some pair is within Δ: there the chest is the transfer's, and
 * the hands' and the head's distances are the transfer's (the source's) to rounding, whatever the
 * free joints below the chest do. Elsewhere the hold fades in and out over about 0.6 s. The targets
 * are taken once ({@link #solved}), from the smoothed row (R_j the smoothed chest's: the rows are
 * smoothed unheld) or, without smoothing, from the solved row; every later row of the frame (in the
 * floors) gets the same targets ({@link #write}), the clip floor's moved toward the transfer's by
 * its own fraction. A frame with h_t = 0 is left as it is.
 *
 * <p>The fractions and the targets are per frame (4 numbers per chest joint per frame), written by
 * the thread that smooths (or, without smoothing, solves) the frame, before the clip floor reads them.
 */
final class ContactHold {
    private final int[] joints;
    private final int[] parents;
    /** Per chest joint, whether its parent is a chest joint (its position in {@link #joints}), else −1. */
    private final int[] parentIndex;
    private final int[][] columns;
    private final int[][] axes;
    private final double[] fraction;
    /** Per frame with 0 &lt; h_t &lt; 1 the targets (w, x, y, z per chest joint); null elsewhere. */
    private final double[][] targets;

    private ContactHold(Skeleton target, int[] joints, double[] fraction) {
        this.joints = joints;
        this.fraction = fraction;
        this.parents = new int[joints.length];
        this.parentIndex = new int[joints.length];
        this.columns = new int[joints.length][];
        this.axes = new int[joints.length][3];
        for (int i = 0; i < joints.length; i++) {
            parents[i] = target.parent(joints[i]);
            parentIndex[i] = -1;
            for (int k = 0; k < i; k++) {
                if (joints[k] == parents[i]) {
                    parentIndex[i] = k;
                }
            }
            columns[i] = DeviationSmoothing.rotationColumns(target, joints[i]);
            String order = DeviationSmoothing.order(target, joints[i]).name();
            for (int k = 0; k < 3; k++) {
                axes[i][k] = order.charAt(k) - 'X';
            }
        }
        this.targets = new double[fraction.length][];
    }

    /**
     * The hold of a clip on {@code source}'s skeleton retargeted onto {@code target} (one tree) with
     * the joints {@code held} and {@code worldHeld} ({@link EditReach}) and the clip's contact
     * fractions {@code contact} ({@link #frames}; null: no frame near); null where it does not
     * apply: no fractions, fewer than two contact parts, a part with no world-held joint above it, an
     * edited bone between the tops' common ancestor and the tops, no free chest joint, or a chest
     * joint without three distinct rotation axes.
     */
    static ContactHold of(Skeleton source, Skeleton target, boolean[] held, boolean[] worldHeld, ContactFrames contact) {
        int[] joints = contact == null ? null : chestJoints(source, target, held, worldHeld);
        return joints == null ? null : new ContactHold(target, joints, contact.fraction());
    }

    /** The free joints from the contact parts' tops' common ancestor up to the tops (parent first), or null. */
    static int[] chestJoints(Skeleton source, Skeleton target, boolean[] held, boolean[] worldHeld) {
        int[] part = ContactTerms.parts(target);
        int n = target.vertexCount();
        // the top of each part: the world-held joint above its first vertex
        List<Integer> tops = new ArrayList<>();
        List<Integer> seen = new ArrayList<>();
        for (int v = 0; v < n; v++) {
            if (part[v] == 0 || seen.contains(part[v])) {
                continue;
            }
            seen.add(part[v]);
            int top = -1;
            for (int a = v; a >= 0 && top < 0; a = target.parent(a)) {
                if (worldHeld[a]) {
                    top = a;
                }
            }
            if (top < 0) {
                return null;
            }
            if (!tops.contains(top)) {
                tops.add(top);
            }
        }
        if (seen.size() < 2 || tops.size() < 2) {
            return null;
        }
        int ancestor = tops.get(0);
        for (int top : tops) {
            while (!isAncestor(target, ancestor, top)) {
                ancestor = target.parent(ancestor);
            }
        }
        double s = EditReach.uniformScale(source, target);
        List<Integer> chest = new ArrayList<>();
        for (int top : tops) {
            for (int v = top; v != ancestor; v = target.parent(v)) {
                if (EditReach.edited(source, target, v, s)) {
                    return null;
                }
                int p = target.parent(v);
                if (!held[p] && !chest.contains(p)) {
                    chest.add(p);
                }
            }
        }
        if (chest.isEmpty()) {
            return null;
        }
        for (int j : chest) {
            if (DeviationSmoothing.rotationColumns(target, j).length != 3 || DeviationSmoothing.order(target, j) == null) {
                return null;
            }
        }
        // parents come before their children in a BVH tree
        return chest.stream().mapToInt(Integer::intValue).sorted().toArray();
    }

    private static boolean isAncestor(Skeleton s, int a, int v) {
        for (int u = v; u >= 0; u = s.parent(u)) {
            if (u == a) {
                return true;
            }
        }
        return false;
    }

    /**
     * The contact fractions of a clip: h_t per frame (class comment), the pairs between two contact
     * parts, the hands' contact pairs ({@link BodyMap#handContactPairs}: the wrists, each fingertip
     * with the head top) and Δ.
     */
    record ContactFrames(double[] fraction, int[][] pairs, int[][] handPairs, double delta) {
        /**
         * Σ |d' − d| over the hands' contact pairs the source has touching (d &lt; Δ), d their
         * distance in {@code source}, d' in {@code out} (positions): the clip floor's contact error
         * of a frame, on the pairs a viewer sees touch (summed over every pair between the parts,
         * hundreds on hands with finger joints, it weighs the fingers' distances over the hands').
         */
        double error(double[] source, double[] out) {
            double sum = 0;
            for (int[] p : handPairs) {
                double d = ForwardKinematics.distance(source, p[0], p[1]);
                if (d < delta) {
                    sum += Math.abs(ForwardKinematics.distance(out, p[0], p[1]) - d);
                }
            }
            return sum;
        }

        /** Whether some pair between two contact parts is touching (d &lt; Δ) in {@code source} (positions). */
        boolean touching(double[] source) {
            for (int[] p : pairs) {
                if (ForwardKinematics.distance(source, p[0], p[1]) < delta) {
                    return true;
                }
            }
            return false;
        }

        /**
         * The frames of {@code source} where some pair between two contact parts touches
         * ({@link #touching(double[])}, on the positions of the pairs' ends alone) and their spread.
         */
        NearContact nearContact(Motion source) {
            Skeleton s = source.skeleton();
            int[] path = pathsToEnds(s, pairs);
            ForwardKinematics fk = new ForwardKinematics(s);
            double[] row = new double[s.channelCount()];
            boolean[] touching = new boolean[source.frameCount()];
            double[] near = new double[touching.length];
            for (int t = 0; t < touching.length; t++) {
                touching[t] = touching(fk.compute(source.copyFrame(t, row), path).positions());
                near[t] = touching[t] ? 1 : 0;
            }
            return new NearContact(touching, ClipFloor.blurredMaximum(near));
        }
    }

    /**
     * Per frame whether the source's contact parts touch ({@link ContactFrames#touching(double[])}) and
     * n_t, its spread ({@link ClipFloor#blurredMaximum(double[])} of 1 where they touch, 0 elsewhere):
     * the fraction a row near contact moves toward its re-solved row ({@link BlendedResolve}).
     */
    record NearContact(boolean[] touching, double[] spread) {
        /** Whether some frame touches. */
        boolean any() {
            for (boolean b : touching) {
                if (b) {
                    return true;
                }
            }
            return false;
        }
    }

    /**
     * The contact fractions of {@code source} for the contact parts {@code part}
     * ({@link ContactTerms#parts}), or null when no frame has a pair closer than 1.5 Δ.
     */
    static ContactFrames frames(Motion source, int[] part, double delta) {
        Skeleton s = source.skeleton();
        List<int[]> pairs = new ArrayList<>();
        for (int a = 0; a < part.length; a++) {
            for (int b = a + 1; b < part.length; b++) {
                if (ContactTerms.betweenParts(part[a], part[b])) {
                    pairs.add(new int[] {a, b});
                }
            }
        }
        int[] path = pathsToEnds(s, pairs.toArray(new int[0][]));
        ForwardKinematics fk = new ForwardKinematics(s);
        double[] row = new double[s.channelCount()];
        int frames = source.frameCount();
        double[] close = new double[frames];
        boolean any = false;
        for (int t = 0; t < frames; t++) {
            double[] x = fk.compute(source.copyFrame(t, row), path).positions();
            for (int[] p : pairs) {
                close[t] = Math.max(close[t], ContactTerms.closeness(ForwardKinematics.distance(x, p[0], p[1]), delta));
            }
            any |= close[t] > 0;
        }
        if (!any) {
            return null;
        }
        int window = ContactTerms.windowFrames(source.frameTimeSeconds());
        double sigma = window / 2.0;
        int radius = (int) Math.ceil(3 * sigma);
        return new ContactFrames(ClipFloor.blurredMaximum(close, radius, sigma), pairs.toArray(new int[0][]),
                BodyMap.of(s).handContactPairs(), delta);
    }

    /** The vertices {@link ForwardKinematics#compute(double[], int[])} needs for the ends of {@code pairs}. */
    private static int[] pathsToEnds(Skeleton s, int[][] pairs) {
        return ForwardKinematics.pathsTo(s, Arrays.stream(pairs).flatMapToInt(Arrays::stream).distinct().toArray());
    }

    /** h_t. */
    double fraction(int t) {
        return fraction[t];
    }

    /**
     * Frame {@code t}'s final row before the floors ({@code row}, changed in place: smoothed, or as solved) and the transfer's: takes the
     * frame's targets from the row and writes them ({@link #write}).
     */
    void solved(double[] row, double[] transferRow, int t, ForwardKinematics rowKinematics,
            ForwardKinematics transferKinematics) {
        double h = fraction[t];
        if (h > 0 && h < 1) {
            targets[t] = targets(row, transferRow, h, rowKinematics, transferKinematics);
        }
        write(row, transferRow, t, 0, rowKinematics, transferKinematics);
    }

    /** slerp(R_j, R̃_j, h) of each chest joint, R_j in {@code row}, R̃_j in {@code transferRow}. */
    private double[] targets(double[] row, double[] transferRow, double h, ForwardKinematics rowKinematics,
            ForwardKinematics transferKinematics) {
        double[] solved = rowKinematics.compute(row).rotations();
        double[] held = transferKinematics.compute(transferRow).rotations();
        double[] q = new double[4 * joints.length];
        for (int i = 0; i < joints.length; i++) {
            System.arraycopy(slerp(rotation(solved, joints[i]), rotation(held, joints[i]), h), 0, q, 4 * i, 4);
        }
        return q;
    }

    /** The unit quaternion of vertex v's world rotation in {@code rotations} (9 per vertex). */
    private static double[] rotation(double[] rotations, int v) {
        return PoseTransfer.quaternion(Arrays.copyOfRange(rotations, 9 * v, 9 * v + 9));
    }

    /**
     * Writes into {@code row} the chest joints' angles of frame {@code t}'s targets, each moved the
     * fraction {@code towardTransfer} on to the transfer's world rotation (0: the targets); the other
     * channels are left, so the world-held tops must be derived after it. A frame with h_t = 0 is
     * left as it is. The kinematics are buffers.
     */
    void write(double[] row, double[] transferRow, int t, double towardTransfer, ForwardKinematics rowKinematics,
            ForwardKinematics transferKinematics) {
        double h = fraction[t];
        if (h <= 0) {
            return;
        }
        if (h < 1 && targets[t] == null) {
            throw new IllegalStateException("frame " + t + "'s chest targets were not taken");
        }
        double[] solved = rowKinematics.compute(row).rotations();
        double[] held = transferKinematics.compute(transferRow).rotations();
        double[][] world = new double[joints.length][];
        double[] reference = new double[3];
        double[] local = new double[4];
        for (int i = 0; i < joints.length; i++) {
            double[] transferRotation = rotation(held, joints[i]);
            double[] q = h >= 1 ? transferRotation : Arrays.copyOfRange(targets[t], 4 * i, 4 * i + 4);
            if (towardTransfer > 0) {
                q = slerp(q, transferRotation, towardTransfer);
            }
            world[i] = q;
            double[] parent = parentIndex[i] >= 0 ? world[parentIndex[i]] : rotation(solved, parents[i]);
            DeviationSmoothing.multiply(new double[] {parent[0], -parent[1], -parent[2], -parent[3]}, 0, q, local);
            double[] angles = DeviationSmoothing.taitBryanAngles(local, axes[i]);
            // the transfer's triple as the reference: its branch at h = 1, and no flip where the row's
            // own angles are near gimbal lock
            for (int k = 0; k < 3; k++) {
                reference[k] = transferRow[columns[i][k]];
            }
            double[] nearest = DeviationSmoothing.nearestTriple(angles, reference);
            for (int k = 0; k < 3; k++) {
                row[columns[i][k]] = nearest[k];
            }
        }
    }

    /** q0 exp(a log(q0⁻¹ q1)), the shorter way round (unit quaternions w, x, y, z). */
    static double[] slerp(double[] q0, double[] q1, double a) {
        double dot = q0[0] * q1[0] + q0[1] * q1[1] + q0[2] * q1[2] + q0[3] * q1[3];
        double sign = dot < 0 ? -1 : 1;
        dot = Math.min(1, sign * dot);
        double angle = Math.acos(dot);
        double[] q = new double[4];
        if (angle < 1e-12) {
            for (int k = 0; k < 4; k++) {
                q[k] = q0[k] + a * (sign * q1[k] - q0[k]);
            }
        } else {
            double w0 = Math.sin((1 - a) * angle) / Math.sin(angle);
            double w1 = sign * Math.sin(a * angle) / Math.sin(angle);
            for (int k = 0; k < 4; k++) {
                q[k] = w0 * q0[k] + w1 * q1[k];
            }
        }
        double norm = Math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        for (int k = 0; k < 4; k++) {
            q[k] /= norm;
        }
        return q;
    }
}
