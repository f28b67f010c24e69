package org.retarget.pipeline;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.apache.commons.geometry.euclidean.threed.rotation.AxisSequence;
import org.retarget.skeleton.Channel;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * Zero-phase Gaussian smoothing of what the solver changed, not of the motion itself. For every
 * joint, the deviation of the solved local rotation R̂_t from the angle-transfer rotation R_t,
 * <pre>  r_t = log(R_t⁻¹ R̂_t)   (a rotation vector, |r_t| ≤ π),</pre>
 * is replaced by
 * <pre>  r̃_t = Σ_s g(s − t) r_s / Σ_s g(s − t),   g(k) = exp(−k² / 2σ²),  |s − t| ≤ ⌈3σ⌉,</pre>
 * (the kernel renormalised at the clip's ends), and the output rotation is R_t · exp(r̃_t), written
 * back as the joint's Euler angles in its own order — of the two Euler triples of a rotation and
 * their 2π shifts, the one nearest the solved angles. The deviation is taken between rotations, not
 * between Euler triples, because near gimbal lock the solver may reach the same rotation through
 * another triple (docs/dgp.md, "Measurements behind the code"). Joints with other than three
 * rotation channels, or a repeated axis, get the same smoothing on each angle's wrapped difference.
 * A deviation past a half turn: r_s and r_s − 2π r_s/|r_s| are the same rotation, and each r_s of a
 * joint with |r_s| or |r_t| above π/2 enters frame t's sum as whichever of the two lies nearer r_t
 * (else a deviation crossing π, whose log flips from about +π u to −π u, would average to about 0:
 * the transfer's rotation where the solve turned the joint half round).
 *
 * <p><b>The side of a large correction.</b> The same correction seen from the parent's side,
 * <pre>  l_t = log(R̂_t R_t⁻¹) = R_t r_t,</pre>
 * is smooth where r_t is not: a correction about an axis fixed in the parent's frame (on a joint's
 * first Euler channel, say) is conjugated by R_t in the joint's own frame and turns with the source's
 * angles there; a correction fixed in the joint's frame (its last channel) turns on the parent's side.
 * Where a joint's |r_s| reaches {@value #SIDE_RADIANS} rad within frame t's kernel (and none passes
 * π/2), frame t averages l_s instead when the parent's side curves at most {@value #SIDE_CURVATURE}
 * times as much there — the curvature ‖Σ_k (k² − m) d_{c+k}‖² of the least-squares parabola through
 * the widest symmetric window |k| ≤ h of the kernel's frames of t's segment, centred at c nearest t
 * (m the mean of k²; noise alternating from frame to frame mostly cancels in it) — and puts the
 * average back as exp(l̃_t) · R_t. Elsewhere the two sides' averages differ by about |r| times the
 * turn of R_t across the kernel, or the curvatures by the solve's own noise rather than by a side's
 * turning, and the joint's own side is kept.
 *
 * <p>The source's own motion — every frequency of it — is carried by R_t untouched; only the
 * frame-to-frame noise a per-frame solve leaves in the correction (each frame stops somewhere in a
 * flat valley of its stress, METHOD.md §3) and the steps where it changes basin are smoothed.
 * Position channels are copied. Not in the paper.
 */
public final class DeviationSmoothing {
    /** A change of the rotation vector below this many radians leaves a frame's angles as solved. */
    static final double UNCHANGED = 1e-12;

    private DeviationSmoothing() {
    }

    /**
     * {@code solved} with its rotation channels' deviation from {@code transfer} (same skeleton
     * and frames) smoothed over σ = {@code sigmaFrames}; σ = 0 returns {@code solved}.
     */
    public static Motion smooth(Motion solved, Motion transfer, double sigmaFrames) {
        if (!(sigmaFrames >= 0) || Double.isInfinite(sigmaFrames)) {
            throw new IllegalArgumentException("smoothing must be >= 0 frames, was " + sigmaFrames);
        }
        if (solved.frameCount() != transfer.frameCount()
                || !solved.skeleton().sameTopology(transfer.skeleton())) {
            throw new IllegalArgumentException("the solved and transfer motions differ in frames or channels");
        }
        if (sigmaFrames == 0 || solved.frameCount() < 2) {
            return solved;
        }
        double[] out = solved.values();
        smoothInPlace(out, transfer, sigmaFrames);
        return Motion.ofOwned(solved.skeleton(), solved.frameTimeSeconds(), solved.frameCount(), out);
    }

    /**
     * {@link #smooth} on {@code solved}, the rows of a motion on {@code transfer}'s skeleton with as
     * many frames, changed in place (a long clip is not copied).
     */
    static void smoothInPlace(double[] solved, Motion transfer, double sigmaFrames) {
        smoothInPlace(solved, transfer, sigmaFrames, null);
    }

    /**
     * {@link #smoothInPlace(double[], Motion, double)}, not averaging across the cuts of
     * {@code segment} ({@link #segments}; null: none).
     */
    static void smoothInPlace(double[] solved, Motion transfer, double sigmaFrames, int[] segment) {
        Trailing smoothing = new Trailing(transfer, sigmaFrames, segment, solved, solved);
        for (int t = 0; t < transfer.frameCount(); t++) {
            smoothing.add(t);
        }
    }

    /** A cut: a frame whose change of angles is this many times the clip's median change. */
    static final double CUT_FACTOR = 20;
    /** ... and at least this many radians summed over the rotation channels ... */
    static final double CUT_RADIANS = 1.0;
    /** ... and this many times the larger change of the frames before and after (fast motion is no cut). */
    static final double CUT_ISOLATION = 5;

    /**
     * The segment of every frame: a new one starts where the motion jumps (the T-pose first frame of
     * many CMU files, a cut between takes): the change from the previous frame — over the joints with
     * three distinct rotation axes the angle 2·acos|q_{t−1}·q_t| between their rotations, so that a
     * rotation written as another Euler triple is no change, plus each other rotation channel's
     * wrapped difference, less the largest of these terms (a jump of the body, not of one joint: a toe
     * turning half round in one frame is none) — is over {@value #CUT_FACTOR} × the clip's median, over {@value #CUT_RADIANS} rad,
     * and over {@value #CUT_ISOLATION} × the changes just before and after it (a jump in a clip, not
     * a fast movement). The smoothing does not average across a cut.
     */
    static int[] segments(Motion motion) {
        Skeleton skeleton = motion.skeleton();
        int frames = motion.frameCount();
        double[] values = motion.values();
        int channels = skeleton.channelCount();
        List<int[]> rotationList = new ArrayList<>();
        List<int[]> axisList = new ArrayList<>();
        List<Integer> angleList = new ArrayList<>();
        for (int v = 0; v < skeleton.vertexCount(); v++) {
            int[] columns = rotationColumns(skeleton, v);
            AxisSequence order = columns.length == 3 ? order(skeleton, v) : null;
            if (order != null) {
                rotationList.add(columns);
                axisList.add(order.name().chars().map(c -> c - 'X').toArray());
            } else {
                for (int c : columns) {
                    angleList.add(c);
                }
            }
        }
        double[] change = new double[frames];
        if (frames < 2) {
            return new int[frames];
        }
        // each frame's quaternions once: frame t's are frame t + 1's previous
        int joints = rotationList.size();
        double[] previous = new double[4 * joints];
        double[] current = new double[4 * joints];
        double[] q = new double[4];
        for (int j = 0; j < joints; j++) {
            eulerQuaternion(values, 0, rotationList.get(j), axisList.get(j), q);
            System.arraycopy(q, 0, previous, 4 * j, 4);
        }
        for (int t = 1; t < frames; t++) {
            double sum = 0;
            double largest = 0;
            for (int j = 0; j < joints; j++) {
                eulerQuaternion(values, t * channels, rotationList.get(j), axisList.get(j), q);
                System.arraycopy(q, 0, current, 4 * j, 4);
                int i = 4 * j;
                double dot = Math.abs(previous[i] * current[i] + previous[i + 1] * current[i + 1]
                        + previous[i + 2] * current[i + 2] + previous[i + 3] * current[i + 3]);
                double angle = 2 * StrictArcs.acos(Math.min(1, dot));
                sum += angle;
                largest = Math.max(largest, angle);
            }
            for (int c : angleList) {
                double angle = Math.abs(Angles.wrap(values[t * channels + c] - values[(t - 1) * channels + c]));
                sum += angle;
                largest = Math.max(largest, angle);
            }
            change[t] = sum - largest;
            double[] swap = previous;
            previous = current;
            current = swap;
        }
        double[] sorted = Arrays.copyOfRange(change, 1, frames);
        Arrays.sort(sorted);
        double median = sorted.length == 0 ? 0 : sorted[sorted.length / 2];
        int[] segment = new int[frames];
        for (int t = 1; t < frames; t++) {
            double neighbours = Math.max(t >= 2 ? change[t - 1] : 0, t + 1 < frames ? change[t + 1] : 0);
            boolean cut = change[t] > CUT_FACTOR * median && change[t] > CUT_RADIANS
                    && change[t] > CUT_ISOLATION * neighbours;
            segment[t] = segment[t - 1] + (cut ? 1 : 0);
        }
        return segment;
    }

    /**
     * g(0..⌈3σ⌉), no further than {@code maxRadius} (the clip's last frame: a wider kernel reads
     * nothing more); g(0) = 1 even where 2σ² underflows to 0.
     */
    private static double[] kernel(double sigma, int maxRadius) {
        int radius = (int) Math.min(Math.ceil(3 * sigma), maxRadius);
        double[] g = new double[radius + 1];
        g[0] = 1;
        for (int k = 1; k <= radius; k++) {
            g[k] = Math.exp(-k * (double) k / (2 * sigma * sigma));
        }
        return g;
    }

    /** The columns of the rotation channels of {@code v}, in channel order. */
    static int[] rotationColumns(Skeleton skeleton, int v) {
        int count = 0;
        for (int k = 0; k < skeleton.channelCount(v); k++) {
            count += skeleton.channel(v, k).isRotation() ? 1 : 0;
        }
        int[] columns = new int[count];
        int i = 0;
        for (int k = 0; k < skeleton.channelCount(v); k++) {
            if (skeleton.channel(v, k).isRotation()) {
                columns[i++] = skeleton.channelStart(v) + k;
            }
        }
        return columns;
    }

    /** The joint's three rotation axes as a Tait–Bryan sequence, or null when an axis repeats. */
    static AxisSequence order(Skeleton skeleton, int v) {
        StringBuilder name = new StringBuilder(3);
        for (int k = 0; k < skeleton.channelCount(v); k++) {
            Channel c = skeleton.channel(v, k);
            if (c.isRotation()) {
                name.append((char) ('X' + c.axis()));
            }
        }
        String s = name.toString();
        boolean distinct = s.charAt(0) != s.charAt(1) && s.charAt(1) != s.charAt(2) && s.charAt(0) != s.charAt(2);
        return distinct ? AxisSequence.valueOf(s) : null;
    }

    /**
     * The smoothing of rows solved in order, frame by frame: {@link #add}(t) takes frame t's
     * deviation once its row of {@code solved} is final, and smooths into {@code out} every frame
     * whose kernel that completes (frame t − ⌈3σ⌉; at the last frame, the rest). The deviations
     * are kept for the kernel's width only, and the figures are those of smoothing the whole clip:
     * each frame's sums run over the same frames in the same order. Not safe for concurrent use;
     * one thread may add frames while another reads the rows of {@code out} {@link #done()} says
     * are final only through a happens-before edge (a task handed over).
     */
    static final class Trailing {
        private final Motion transfer;
        private final double[] solved;
        private final double[] out;
        private final int channels;
        private final int frames;
        private final double[] kernel;
        private final int[] segment;
        /** The rotation columns of each joint smoothed as a rotation, its axis sequence and axes. */
        private final int[][] rotations;
        private final int[][] axes;
        /** The other rotation channels, each smoothed on its own. */
        private final int[] angles;
        /** Per slot (frame t at t mod slots): 3 per rotation, then 1 per angle. */
        private final double[][] deviation;
        /** Per slot: l_t = R_t r_t of each rotation (3 per rotation), the deviation on the parent's side. */
        private final double[][] parentDeviation;
        /** Per slot: |r_t| of each rotation. */
        private final double[][] size;
        /** Per slot: the transfer's quaternion of each rotation. */
        private final double[][] transferQuaternion;
        /** Per slot: whether some rotation's deviation is above π/2. */
        private final boolean[] pastQuarterTurn;
        /** A slot's deviations with the half-turn ones next to the smoothed frame's. */
        private final double[] aligned;
        private final double[] sums;
        /** Frame t's Σ_s g(s − t) l_s of each rotation. */
        private final double[] parentSums;
        private final double[] q = new double[4];
        private final double[] solvedQuaternion = new double[4];
        private final double[] d = new double[4];
        private final double[] baseAngles = new double[3];
        private final double[] reference = new double[3];
        private final double[] step = new double[4];
        private final double[] result = new double[4];
        private int done;

        /**
         * @param solved the rows as solved, on {@code transfer}'s skeleton with as many frames
         * @param out where the smoothed rows go: {@code solved} itself (in place) or rows of the same size
         * @param segment the cuts ({@link #segments}); null: none
         */
        Trailing(Motion transfer, double sigmaFrames, int[] segment, double[] solved, double[] out) {
            Skeleton skeleton = transfer.skeleton();
            this.transfer = transfer;
            this.solved = solved;
            this.out = out;
            this.channels = skeleton.channelCount();
            this.frames = transfer.frameCount();
            if (solved.length != frames * channels || out.length != solved.length) {
                throw new IllegalArgumentException("the solved and transfer motions differ in frames or channels");
            }
            boolean none = sigmaFrames == 0 || frames < 2;
            this.kernel = none ? new double[] {1} : kernel(sigmaFrames, frames - 1);
            this.segment = segment != null ? segment : new int[frames];
            List<int[]> rotationList = new ArrayList<>();
            List<AxisSequence> orderList = new ArrayList<>();
            List<Integer> angleList = new ArrayList<>();
            for (int v = 0; v < skeleton.vertexCount() && !none; v++) {
                int[] columns = rotationColumns(skeleton, v);
                AxisSequence order = columns.length == 3 ? order(skeleton, v) : null;
                if (order != null) {
                    rotationList.add(columns);
                    orderList.add(order);
                } else {
                    for (int c : columns) {
                        angleList.add(c);
                    }
                }
            }
            this.rotations = rotationList.toArray(new int[0][]);
            this.axes = new int[rotations.length][3];
            for (int j = 0; j < rotations.length; j++) {
                for (int k = 0; k < 3; k++) {
                    axes[j][k] = orderList.get(j).name().charAt(k) - 'X';
                }
            }
            this.angles = angleList.stream().mapToInt(Integer::intValue).toArray();
            int slots = Math.min(frames, 2 * (kernel.length - 1) + 1);
            this.deviation = new double[slots][3 * rotations.length + angles.length];
            this.parentDeviation = new double[slots][3 * rotations.length];
            this.size = new double[slots][rotations.length];
            this.transferQuaternion = new double[slots][4 * rotations.length];
            this.pastQuarterTurn = new boolean[slots];
            this.aligned = new double[3 * rotations.length + angles.length];
            this.sums = new double[3 * rotations.length + angles.length];
            this.parentSums = new double[3 * rotations.length];
        }

        /** Frame {@code t}'s row of {@code solved} is final (t = 0, 1, … in order); returns {@link #done()}. */
        int add(int t) {
            if (out != solved) {
                System.arraycopy(solved, t * channels, out, t * channels, channels);
            }
            if (kernel.length > 1) {
                deviations(t);
            }
            int radius = kernel.length - 1;
            int last = t == frames - 1 ? t : t - radius;
            while (done <= last) {
                smoothFrame(done++);
            }
            return done;
        }

        /** ⌈3σ⌉ (0 without smoothing): frame t is smoothed once frame t + radius() is added. */
        int radius() {
            return kernel.length - 1;
        }

        /** The frames of {@code out} smoothed so far: 0 … done() − 1. */
        int done() {
            return done;
        }

        /** r_t of every joint: the log of R_t⁻¹ R̂_t, or an angle's wrapped difference. */
        private void deviations(int t) {
            double[] r = deviation[t % deviation.length];
            double[] quaternions = transferQuaternion[t % deviation.length];
            // a method per joint: short loops here, so a cold run compiles no copy of this one on the stack
            boolean past = false;
            double[] sizes = size[t % deviation.length];
            double[] l = parentDeviation[t % deviation.length];
            for (int j = 0; j < rotations.length; j++) {
                sizes[j] = rotationDeviation(t, j, r, quaternions);
                past |= sizes[j] > QUARTER_TURN;
                rotate(quaternions, 4 * j, r, 3 * j, l);
            }
            pastQuarterTurn[t % deviation.length] = past;
            for (int i = 0; i < angles.length; i++) {
                int c = angles[i];
                r[3 * rotations.length + i] = Angles.wrap(solved[t * channels + c] - transfer.value(t, c));
            }
        }

        /** r_t of rotation j into r[3j…], the transfer's quaternion into quaternions[4j…]; returns |r_t|. */
        private double rotationDeviation(int t, int j, double[] r, double[] quaternions) {
            int[] columns = rotations[j];
            for (int k = 0; k < 3; k++) {
                baseAngles[k] = transfer.value(t, columns[k]);
            }
            eulerQuaternion(baseAngles, 0, FIRST_THREE, axes[j], q);
            System.arraycopy(q, 0, quaternions, 4 * j, 4);
            if (sameAngles(solved, t * channels, columns, baseAngles)) {
                // a joint the solve held: the same quaternion, bit for bit, without the trigonometry
                System.arraycopy(q, 0, solvedQuaternion, 0, 4);
            } else {
                eulerQuaternion(solved, t * channels, columns, axes[j], solvedQuaternion);
            }
            // d = conj(q) · solved
            q[1] = -q[1];
            q[2] = -q[2];
            q[3] = -q[3];
            multiply(q, 0, solvedQuaternion, d);
            double sign = d[0] < 0 ? -1 : 1;
            double w = sign * d[0];
            double x = sign * d[1];
            double y = sign * d[2];
            double z = sign * d[3];
            double sine = Math.sqrt(x * x + y * y + z * z);
            // log: angle 2·atan2(|v|, w) about v / |v|; 2v in the limit |v| → 0
            double scale = sine < 1e-12 ? 2 : 2 * StrictArcs.atan2(sine, w) / sine;
            r[3 * j] = scale * x;
            r[3 * j + 1] = scale * y;
            r[3 * j + 2] = scale * z;
            return scale * sine;
        }

        /** Whether {@code values[row + columns[k]]} is {@code angles[k]} bit for bit, k = 0, 1, 2. */
        private static boolean sameAngles(double[] values, int row, int[] columns, double[] angles) {
            for (int k = 0; k < 3; k++) {
                if (Double.doubleToRawLongBits(values[row + columns[k]]) != Double.doubleToRawLongBits(angles[k])) {
                    return false;
                }
            }
            return true;
        }

        /**
         * Frame t of {@code out}: Σ_s g(s − t) r_s / Σ_s g(s − t) over the frames of t's segment
         * within the kernel's radius, applied to the transfer's rotation (or added to the angle).
         */
        private void smoothFrame(int t) {
            if (kernel.length == 1) {
                return;
            }
            int radius = kernel.length - 1;
            Arrays.fill(sums, 0);
            Arrays.fill(parentSums, 0);
            double weight = 0;
            for (int s = Math.max(0, t - radius); s <= Math.min(frames - 1, t + radius); s++) {
                if (segment[s] != segment[t]) {
                    continue;
                }
                double g = kernel[Math.abs(s - t)];
                double[] rs = deviation[s % deviation.length];
                if (s != t && (pastQuarterTurn[s % deviation.length] || pastQuarterTurn[t % deviation.length])) {
                    rs = nearer(rs, deviation[t % deviation.length]);
                }
                accumulate(sums, g, rs);
                accumulate(parentSums, g, parentDeviation[s % deviation.length]);
                weight += g;
            }
            double[] r = deviation[t % deviation.length];
            for (int j = 0; j < rotations.length; j++) {
                boolean onParentSide = parentSide(t, j, radius);
                smoothRotation(t, j, onParentSide ? parentSums : sums,
                        onParentSide ? parentDeviation[t % deviation.length] : r, weight, onParentSide);
            }
            for (int i = 0; i < angles.length; i++) {
                int k = 3 * rotations.length + i;
                // next to the solved value: no 2π jump from it
                out[t * channels + angles[i]] += sums[k] / weight - r[k];
            }
        }

        /**
         * Whether frame t smooths rotation j on the parent's side: some |r_s| of its kernel's frames
         * (of t's segment) reaches {@value #SIDE_RADIANS}, none passes π/2, and the parent's side curves
         * at most {@value #SIDE_CURVATURE} times as much over them (see the class comment); at least three frames.
         */
        private boolean parentSide(int t, int j, int radius) {
            int from = Math.max(0, t - radius);
            int to = Math.min(frames - 1, t + radius);
            double largest = 0;
            for (int s = from; s <= to; s++) {
                if (segment[s] == segment[t]) {
                    largest = Math.max(largest, size[s % deviation.length][j]);
                }
            }
            if (largest < SIDE_RADIANS || largest > QUARTER_TURN) {
                return false;
            }
            // the frames of t's segment in its kernel, and the widest symmetric window in them nearest t
            while (segment[from] != segment[t]) {
                from++;
            }
            while (segment[to] != segment[t]) {
                to--;
            }
            int half = (to - from) / 2;
            if (half == 0) {
                return false;
            }
            int centre = Math.max(from + half, Math.min(to - half, t));
            return curvature(parentDeviation, centre, half, 3 * j)
                    <= SIDE_CURVATURE * curvature(deviation, centre, half, 3 * j);
        }

        /**
         * ‖Σ_k (k² − m) d_{t+k}‖², |k| ≤ h, m the mean of k²: the curvature of the least-squares parabola through
         * the three values at {@code k} of the slots' {@code d} over 2h + 1 frames, up to a factor (noise
         * alternating from frame to frame mostly cancels in it; at h = 1 it is the second difference).
         */
        private double curvature(double[][] d, int t, int h, int k) {
            double m = h * (h + 1) / 3.0;
            double sum = 0;
            for (int i = k; i < k + 3; i++) {
                double c = 0;
                for (int o = -h; o <= h; o++) {
                    c += (o * o - m) * d[(t + o) % deviation.length][i];
                }
                sum += c * c;
            }
            return sum;
        }

        /**
         * Frame t's rotation j of {@code out}: R_t · exp(r̃_t), r̃_t = {@code sum} / {@code weight} (the kernel's
         * average of r_s over t's segment), or {@code onParentSide} exp(l̃_t) · R_t of the average of l_s;
         * {@code own} holds frame t's r_t (l_t).
         */
        private void smoothRotation(int t, int j, double[] sum, double[] own, double weight, boolean onParentSide) {
            double x = sum[3 * j] / weight;
            double y = sum[3 * j + 1] / weight;
            double z = sum[3 * j + 2] / weight;
            double cx = x - own[3 * j];
            double cy = y - own[3 * j + 1];
            double cz = z - own[3 * j + 2];
            if (cx * cx + cy * cy + cz * cz > UNCHANGED * UNCHANGED) {
                // (else nothing to smooth here, e.g. no correction at all: the solved angles, bit for bit)
                applyCorrection(out, t * channels, rotations[j], axes[j], transferQuaternion[t % deviation.length],
                        4 * j, onParentSide, x, y, z, reference, step, result);
            }
        }

        /**
         * {@code rs}, or {@link #aligned} holding it with each rotation's r_s replaced by
         * r_s − 2π r_s/|r_s| (the same rotation) where that lies nearer {@code rt}'s.
         */
        private double[] nearer(double[] rs, double[] rt) {
            double[] out = rs;
            for (int j = 0; j < rotations.length; j++) {
                int k = 3 * j;
                double norm = Math.sqrt(rs[k] * rs[k] + rs[k + 1] * rs[k + 1] + rs[k + 2] * rs[k + 2]);
                if (norm < 1e-12) {
                    continue;
                }
                double f = 1 - 2 * Math.PI / norm;
                double same = distanceSquared(rs[k], rs[k + 1], rs[k + 2], rt, k);
                double other = distanceSquared(f * rs[k], f * rs[k + 1], f * rs[k + 2], rt, k);
                if (other < same) {
                    if (out == rs) {
                        System.arraycopy(rs, 0, aligned, 0, rs.length);
                        out = aligned;
                    }
                    out[k] = f * rs[k];
                    out[k + 1] = f * rs[k + 1];
                    out[k + 2] = f * rs[k + 2];
                }
            }
            return out;
        }
    }

    /** From this |r| (radians) on, within a frame's kernel, the smoothing takes the parent's side ... */
    static final double SIDE_RADIANS = 0.2;
    /** ... where the parent's side curves at most this share of the joint's own side's (squared norms). */
    static final double SIDE_CURVATURE = 0.1;

    /** Past this |r| (π/2) a deviation may enter a neighbour's sum as its other representation. */
    static final double QUARTER_TURN = Math.PI / 2;

    private static double distanceSquared(double x, double y, double z, double[] r, int k) {
        double dx = x - r[k];
        double dy = y - r[k + 1];
        double dz = z - r[k + 2];
        return dx * dx + dy * dy + dz * dz;
    }

    private static final int[] FIRST_THREE = {0, 1, 2};

    /** sums += g · r, component by component. */
    private static void accumulate(double[] sums, double g, double[] r) {
        for (int k = 0; k < sums.length; k++) {
            sums[k] += g * r[k];
        }
    }

    /**
     * Into {@code result} (a full row): the row {@code solved} with each joint's deviation from the
     * row {@code transfer} (same skeleton) scaled by {@code keep}, R · exp(keep · log(R⁻¹ R̂)) for a
     * joint of three distinct rotation axes (the Euler triple nearest the solved one), the wrapped
     * difference of each angle scaled for the others; position channels from {@code solved}.
     * {@code keep} = 1 gives the solved rotations, 0 the transfer's.
     */
    static void scaleDeviation(Skeleton skeleton, double[] solved, double[] transfer, double keep, double[] result) {
        System.arraycopy(solved, 0, result, 0, result.length);
        double[] q = new double[4];
        double[] r = new double[4];
        double[] d = new double[4];
        double[] reference = new double[3];
        double[] step = new double[4];
        double[] product = new double[4];
        int[] axes = new int[3];
        for (int v = 0; v < skeleton.vertexCount(); v++) {
            int[] columns = rotationColumns(skeleton, v);
            AxisSequence order = columns.length == 3 ? order(skeleton, v) : null;
            if (order == null) {
                for (int c : columns) {
                    result[c] = transfer[c] + keep * Angles.wrap(solved[c] - transfer[c]);
                }
                continue;
            }
            for (int k = 0; k < 3; k++) {
                axes[k] = order.name().charAt(k) - 'X';
            }
            eulerQuaternion(solved, 0, columns, axes, r);
            eulerQuaternion(transfer, 0, columns, axes, q);
            // d = conj(q) · r, the deviation; its log scaled by keep is applied to q
            q[1] = -q[1];
            q[2] = -q[2];
            q[3] = -q[3];
            multiply(q, 0, r, d);
            q[1] = -q[1];
            q[2] = -q[2];
            q[3] = -q[3];
            double sign = d[0] < 0 ? -1 : 1;
            double sine = Math.sqrt(d[1] * d[1] + d[2] * d[2] + d[3] * d[3]);
            if (sine < UNCHANGED) {
                continue;
            }
            double scale = sign * keep * 2 * StrictArcs.atan2(sine, sign * d[0]) / sine;
            applyCorrection(result, 0, columns, axes, q, 0, false, scale * d[1], scale * d[2], scale * d[3], reference,
                    step, product);
        }
    }

    /**
     * Writes into the row at {@code row} the Euler triple (in {@code order}, nearest the row's own)
     * of the transfer's quaternion at {@code transfer[at…]} times exp of the rotation vector r — or,
     * {@code onParentSide}, of exp(r) times it. A method of its own per frame, so the JIT compiles it
     * once rather than inside the frame loop.
     */
    private static void applyCorrection(double[] out, int row, int[] columns, int[] axes, double[] transfer,
            int at, boolean onParentSide, double rx, double ry, double rz, double[] reference, double[] step,
            double[] result) {
        double angle = Math.sqrt(rx * rx + ry * ry + rz * rz);
        double half = angle / 2;
        double s = angle < 1e-12 ? 0.5 : Math.sin(half) / angle;
        step[0] = Math.cos(half);
        step[1] = s * rx;
        step[2] = s * ry;
        step[3] = s * rz;
        if (onParentSide) {
            multiply(step, 0, transfer, at, result);
        } else {
            multiply(transfer, at, step, result);
        }
        double[] angles = taitBryanAngles(result, axes);
        for (int k = 0; k < 3; k++) {
            reference[k] = out[row + columns[k]];
        }
        double[] nearest = nearestTriple(angles, reference);
        for (int k = 0; k < 3; k++) {
            out[row + columns[k]] = nearest[k];
        }
    }

    /** Above this |sin θ2| a Tait–Bryan triple is taken as at gimbal lock (Commons Geometry's threshold). */
    static final double GIMBAL_LOCK = 0.9999999999;

    /**
     * The intrinsic Tait–Bryan angles (θ1, θ2, θ3), R = R_i(θ1) R_j(θ2) R_k(θ3) about the distinct
     * axes i, j, k = {@code axes}, of the rotation of the quaternion q (w, x, y, z; normalised here),
     * θ2 ∈ [−π/2, π/2]: with e = +1 for a cyclic order (XYZ, YZX, ZXY), −1 otherwise, and R the
     * rotation matrix, sin θ2 = e R_ik, θ1 = atan2(−e R_jk, R_kk), θ3 = atan2(−e R_ij, R_ii); at gimbal
     * lock (|sin θ2| above {@value #GIMBAL_LOCK}) θ3 = 0 and θ1 = atan2(e R_kj, R_jj). The same
     * rotation as Commons Geometry's {@code QuaternionRotation.toAxisAngleSequence} (tested), in
     * plain arithmetic: a cold run compiles and runs it in a fraction of the time (docs/dgp.md).
     */
    static double[] taitBryanAngles(double[] q, int[] axes) {
        double norm = Math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        double w = q[0] / norm;
        double[] v = {q[1] / norm, q[2] / norm, q[3] / norm};
        int i = axes[0];
        int j = axes[1];
        int k = axes[2];
        double e = (j - i + 3) % 3 == 1 ? 1 : -1;
        double sine = e * matrix(w, v, i, k);
        if (Math.abs(sine) > GIMBAL_LOCK) {
            return new double[] {StrictArcs.atan2(e * matrix(w, v, k, j), matrix(w, v, j, j)), Math.copySign(Math.PI / 2, sine), 0};
        }
        return new double[] {StrictArcs.atan2(-e * matrix(w, v, j, k), matrix(w, v, k, k)), StrictArcs.asin(sine),
            StrictArcs.atan2(-e * matrix(w, v, i, j), matrix(w, v, i, i))};
    }

    /** R_ab of the unit quaternion (w, v): δ_ab (1 − 2|v|²) + 2 v_a v_b + 2 w ε_acb v_c. */
    private static double matrix(double w, double[] v, int a, int b) {
        if (a == b) {
            return 1 - 2 * (v[(a + 1) % 3] * v[(a + 1) % 3] + v[(a + 2) % 3] * v[(a + 2) % 3]);
        }
        // the third axis c and the sign of ε_abc
        int c = 3 - a - b;
        double sign = (b - a + 3) % 3 == 1 ? -1 : 1;
        return 2 * (v[a] * v[b] + sign * w * v[c]);
    }

    /**
     * The unit quaternion of the intrinsic rotation R_{a1}(θ1) R_{a2}(θ2) R_{a3}(θ3) — the product
     * of (cos θk/2, sin θk/2 · e_ak) — of the angles in {@code columns} of the row at {@code row}.
     * The same rotation as Commons Geometry's {@code AxisAngleSequence.createRelative} (tested).
     */
    static void eulerQuaternion(double[] values, int row, int[] columns, int[] axes, double[] q) {
        double w = 1;
        double x = 0;
        double y = 0;
        double z = 0;
        for (int k = 0; k < 3; k++) {
            // multiply(q, (cos, sin e_ak)) written out with its zeros: the same arithmetic, no array
            double half = values[row + columns[k]] / 2;
            double bw = Math.cos(half);
            double sin = Math.sin(half);
            double bx = axes[k] == 0 ? sin : 0;
            double by = axes[k] == 1 ? sin : 0;
            double bz = axes[k] == 2 ? sin : 0;
            double nw = w * bw - x * bx - y * by - z * bz;
            double nx = w * bx + x * bw + y * bz - z * by;
            double ny = w * by - x * bz + y * bw + z * bx;
            double nz = w * bz + x * by - y * bx + z * bw;
            w = nw;
            x = nx;
            y = ny;
            z = nz;
        }
        q[0] = w;
        q[1] = x;
        q[2] = y;
        q[3] = z;
    }

    /** out[k…k+2] = the vector v[k…k+2] turned by the unit quaternion q[at…] (w, u): v + 2w (u × v) + 2u × (u × v). */
    private static void rotate(double[] q, int at, double[] v, int k, double[] out) {
        double w = q[at];
        double ux = q[at + 1];
        double uy = q[at + 2];
        double uz = q[at + 3];
        double vx = v[k];
        double vy = v[k + 1];
        double vz = v[k + 2];
        // c = u × v
        double cx = uy * vz - uz * vy;
        double cy = uz * vx - ux * vz;
        double cz = ux * vy - uy * vx;
        out[k] = vx + 2 * (w * cx + uy * cz - uz * cy);
        out[k + 1] = vy + 2 * (w * cy + uz * cx - ux * cz);
        out[k + 2] = vz + 2 * (w * cz + ux * cy - uy * cx);
    }

    /** out = a[from..from+3] · b, Hamilton product (w, x, y, z). */
    static void multiply(double[] a, int from, double[] b, double[] out) {
        multiply(a, from, b, 0, out);
    }

    /** out = a[aFrom..aFrom+3] · b[bFrom..bFrom+3], Hamilton product (w, x, y, z). */
    static void multiply(double[] a, int aFrom, double[] b, int bFrom, double[] out) {
        double aw = a[aFrom];
        double ax = a[aFrom + 1];
        double ay = a[aFrom + 2];
        double az = a[aFrom + 3];
        double bw = b[bFrom];
        double bx = b[bFrom + 1];
        double by = b[bFrom + 2];
        double bz = b[bFrom + 3];
        out[0] = aw * bw - ax * bx - ay * by - az * bz;
        out[1] = aw * bx + ax * bw + ay * bz - az * by;
        out[2] = aw * by - ax * bz + ay * bw + az * bx;
        out[3] = aw * bz + ax * by - ay * bx + az * bw;
    }

    /**
     * Writes into {@code row}'s rotation {@code columns} of one joint the Tait–Bryan triple about
     * {@code axes} of the quaternion q ({@link #taitBryanAngles}) nearest {@code transferRow}'s angles
     * there ({@link #nearestTriple}).
     */
    static void writeNearestTriple(double[] q, int[] axes, int[] columns, double[] transferRow, double[] row) {
        double[] angles = taitBryanAngles(q, axes);
        double[] reference = {transferRow[columns[0]], transferRow[columns[1]], transferRow[columns[2]]};
        double[] nearest = nearestTriple(angles, reference);
        for (int k = 0; k < 3; k++) {
            row[columns[k]] = nearest[k];
        }
    }

    /**
     * Of the Tait–Bryan triples (a, b, c) and (a + π, π − b, c + π) of one rotation, each angle moved
     * by 2π next to {@code reference}, the one nearest {@code reference} (sum of absolute changes).
     */
    static double[] nearestTriple(double[] angles, double[] reference) {
        double[] first = new double[3];
        double[] second = new double[3];
        double firstCost = 0;
        double secondCost = 0;
        double[] other = {angles[0] + Math.PI, Math.PI - angles[1], angles[2] + Math.PI};
        for (int k = 0; k < 3; k++) {
            first[k] = reference[k] + Angles.wrap(angles[k] - reference[k]);
            second[k] = reference[k] + Angles.wrap(other[k] - reference[k]);
            firstCost += Math.abs(first[k] - reference[k]);
            secondCost += Math.abs(second[k] - reference[k]);
        }
        return firstCost <= secondCost ? first : second;
    }
}
