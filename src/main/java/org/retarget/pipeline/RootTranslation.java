package org.retarget.pipeline;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.function.DoubleBinaryOperator;
import java.util.function.IntUnaryOperator;
import org.retarget.skeleton.BodyMap;
import org.retarget.skeleton.Channel;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * What happens to the root's position channels when the morphology changes (METHOD.md §3).
 *
 * <ul>
 * <li>{@link #COPY}: the source values, unchanged (the default; right when the legs keep their
 *     length).</li>
 * <li>{@link #SCALE}: multiplied by the hip-height ratio {@code h(target) / h(source)}, so that
 *     shorter legs do not leave the feet floating and longer ones do not sink them. The up-axis
 *     component is scaled about 0 (the floor of the file), the two horizontal components about
 *     their value on frame 0 (the clip starts where it started; the travelled distance scales).</li>
 * </ul>
 *
 * <p>Hip height {@code h}: the translated joint's height above the lowest foot vertex (foot, toe,
 * toe tip) along the up axis in the clip's own poses, the ratio being the median over
 * {@value #HIP_SAMPLES} frames ({@link #hipRatioInPoses}, shared with {@link PoseTransfer}), so that a
 * rest pose that lies (LaFAN1, Bandai Namco's {@code joint_Root} files) does not give a ratio of 1.
 * Where no sampled frame stands, or the rig has no legs, the rest poses' ratio: the height above
 * the lowest vertex (joint or End Site) in posture 0 (all channels zero, offsets only, eq. (1)).
 */
public enum RootTranslation {
    COPY,
    SCALE;

    /**
     * The hip height of {@code skeleton} along {@code upAxis} (0, 1, 2 for x, y, z): the first
     * root's coordinate minus the smallest coordinate of any vertex, in posture 0. A lowest vertex
     * above the root (an upside-down rest pose) gives a negative value.
     */
    public static double hipHeight(Skeleton skeleton, int upAxis) {
        return hipHeight(skeleton, upAxis, 0);
    }

    /**
     * {@link #hipHeight(Skeleton, int)} of vertex {@code joint}: its coordinate minus the smallest of
     * its subtree (itself included), so that a still root on the floor above which the translated
     * pelvis hangs (Bandai Namco's {@code joint_Root}) is not taken for the lowest point.
     */
    public static double hipHeight(Skeleton skeleton, int upAxis, int joint) {
        double[] x = skeleton.restPositions();
        double lowest = x[3 * joint + upAxis];
        for (int v = joint + 1; v < skeleton.vertexCount(); v++) {
            if (skeleton.tree().isAncestor(joint, v)) {
                lowest = Math.min(lowest, x[3 * v + upAxis]);
            }
        }
        return x[3 * joint + upAxis] - lowest;
    }

    /**
     * The joint that carries the clip's translation: the first root when its position channels
     * change over the frames, else the shallowest joint whose position channels do; where none does
     * (a one-frame or still clip), the shallowest joint with a position channel off 0 (a
     * {@code joint_Root} at the world's origin only places the clip), else the shallowest with
     * position channels, else the first root.
     * Bandai Namco's layout puts a still {@code joint_Root} on the floor and the translation on
     * {@code Hips} below it; files with position channels on every joint repeat a constant OFFSET on
     * the others, so only the translated one changes.
     */
    public static int translatedJoint(Skeleton s, double[] values, int frameCount) {
        int width = s.channelCount();
        return translatedJoint(s, frameCount, (t, column) -> values[t * width + column]);
    }

    /** {@link #translatedJoint(Skeleton, double[], int)} of {@code motion}'s skeleton and values. */
    public static int translatedJoint(Motion motion) {
        return translatedJoint(motion.skeleton(), motion.frameCount(), motion::value);
    }

    /** The values are {@code value(frame, column)}. */
    private static int translatedJoint(Skeleton s, int frameCount, ChannelValues value) {
        int best = -1;
        int bestDepth = Integer.MAX_VALUE;
        int positioned = -1;
        int placed = -1;
        for (int v = 0; v < s.vertexCount(); v++) {
            if (s.tree().depth(v) >= bestDepth) {
                continue;
            }
            for (int k = 0; k < s.channelCount(v); k++) {
                if (s.channel(v, k).isRotation()) {
                    continue;
                }
                int column = s.channelStart(v) + k;
                if (positioned < 0 || s.tree().depth(v) < s.tree().depth(positioned)) {
                    positioned = v;
                }
                if (frameCount > 0 && value.at(0, column) != 0 && (placed < 0 || s.tree().depth(v) < s.tree().depth(placed))) {
                    placed = v;
                }
                boolean moves = false;
                for (int t = 1; t < frameCount && !moves; t++) {
                    moves = value.at(t, column) != value.at(0, column);
                }
                if (moves) {
                    best = v;
                    bestDepth = s.tree().depth(v);
                    break;
                }
            }
        }
        return best >= 0 ? best : placed >= 0 ? placed : Math.max(positioned, 0);
    }

    /**
     * The bone no {@code --scale} changes: the OFFSET of the translated joint {@code joint} when it is
     * not a root and its position channels replace all three components (they carry the clip's
     * translation, which only the root treatment changes: {@link AngleTransfer}), so that scaling it
     * moves no vertex; else −1. Bandai Namco's {@code joint_Root → Hips}.
     */
    public static int unscalableBone(Skeleton s, int joint) {
        if (s.parent(joint) < 0) {
            return -1;
        }
        boolean[] replaced = new boolean[3];
        for (Channel c : s.channels(joint)) {
            if (!c.isRotation()) {
                replaced[c.axis()] = true;
            }
        }
        return replaced[0] && replaced[1] && replaced[2] ? joint : -1;
    }

    /** A clip's channel values by frame and column. */
    @FunctionalInterface
    private interface ChannelValues {
        double at(int frame, int column);
    }

    /**
     * The other axis along which the rest pose stands (hip height at least a fifth of the skeleton's
     * height), or −1 when none does: a lying rest pose (LaFAN1, Rokoko) stands along no axis, and
     * suggesting the one with the larger number would measure along the wrong one.
     */
    public static int standingAxis(Skeleton s, int upAxis, int joint) {
        double[] x = s.restPositions();
        List<BodyMap.Leg> legs = BodyMap.of(s).legs();
        int best = -1;
        for (int a = 0; a < 3; a++) {
            boolean feetDown = true;
            for (BodyMap.Leg leg : legs) {
                // legs spread along ±a (LaFAN1's rest pose) do not stand along a: every foot is below
                feetDown &= leg.foot() < 0 || x[3 * joint + a] - x[3 * leg.foot() + a] >= 0.2 * s.height();
            }
            if (a != upAxis && feetDown && hipHeight(s, a, joint) >= 0.2 * s.height()
                    && (best < 0 || hipHeight(s, a, joint) > hipHeight(s, best, joint))) {
                best = a;
            }
        }
        return best;
    }

    /** Frames whose poses give the hip-height ratio. */
    static final int HIP_SAMPLES = 16;

    /** A frame posed on the source and on the target skeleton. */
    interface PosedFrame {
        /** The world positions {source, target} of frame {@code t} (arrays that may be reused). */
        double[][] positions(int t);
    }

    /**
     * The hip-height ratio in the clip's own poses: over {@value #HIP_SAMPLES} evenly spaced frames,
     * h = the pelvis's coordinate along the up axis minus the lowest of the feet's; the median of
     * h_target / h_source over the frames where the source stands (h_source above half
     * {@code legLength}) and h_target is positive. NaN where no frame does (a crawl, a lying clip, a
     * rig without feet).
     *
     * @param feet pairs {source vertex, target vertex} of the feet, toes and toe tips ({@link #feet})
     */
    static double hipRatioInPoses(int frames, PosedFrame poses, int sourcePelvis, int targetPelvis, List<int[]> feet,
            int sourceUpAxis, int targetUpAxis, double legLength) {
        return medianInPoses(frames, poses, sourcePelvis, targetPelvis, feet, sourceUpAxis, targetUpAxis, legLength,
                (hs, ht) -> ht / hs);
    }

    /**
     * The hip height of {@code joint} in {@code motion}'s own poses, as {@link #hipRatioInPoses} measures
     * the source's: the median over the sampled frames where it stands of its coordinate along
     * {@code upAxis} minus the lowest of the feet's. NaN where no frame stands or the rig has no feet
     * ({@link #SCALE} then takes the rest poses' ratio).
     */
    public static double hipHeightInPoses(Motion motion, int upAxis, int joint) {
        Skeleton s = motion.skeleton();
        ForwardKinematics fk = new ForwardKinematics(s);
        double[] row = new double[s.channelCount()];
        return medianInPoses(motion.frameCount(), t -> {
            double[] x = fk.compute(motion.copyFrame(t, row)).positions();
            return new double[][] {x, x};
        }, joint, joint, feet(s, v -> v), upAxis, upAxis, legLength(s, joint), (hs, ht) -> hs);
    }

    /**
     * The median of {@code value(h_source, h_target)} over the sampled frames of
     * {@link #hipRatioInPoses} where the source stands and h_target is positive; NaN where none does.
     */
    private static double medianInPoses(int frames, PosedFrame poses, int sourcePelvis, int targetPelvis,
            List<int[]> feet, int sourceUpAxis, int targetUpAxis, double legLength, DoubleBinaryOperator value) {
        int count = Math.min(HIP_SAMPLES, frames);
        double[] values = new double[count];
        int valid = 0;
        for (int i = 0; i < count && !feet.isEmpty(); i++) {
            int t = count == 1 ? 0 : (int) ((long) i * (frames - 1) / (count - 1));
            double[][] x = poses.positions(t);
            double lowS = Double.POSITIVE_INFINITY;
            double lowT = Double.POSITIVE_INFINITY;
            for (int[] f : feet) {
                lowS = Math.min(lowS, x[0][3 * f[0] + sourceUpAxis]);
                lowT = Math.min(lowT, x[1][3 * f[1] + targetUpAxis]);
            }
            double hs = x[0][3 * sourcePelvis + sourceUpAxis] - lowS;
            double ht = x[1][3 * targetPelvis + targetUpAxis] - lowT;
            if (hs > 0.5 * legLength && ht > 0) {
                values[valid++] = value.applyAsDouble(hs, ht);
            }
        }
        if (valid == 0) {
            return Double.NaN;
        }
        Arrays.sort(values, 0, valid);
        return valid % 2 == 1 ? values[valid / 2] : 0.5 * (values[valid / 2 - 1] + values[valid / 2]);
    }

    /** The pairs {source vertex, target vertex} of every leg's foot, toe and toe tip that {@code targetOf} maps. */
    static List<int[]> feet(Skeleton source, IntUnaryOperator targetOf) {
        List<int[]> feet = new ArrayList<>();
        for (BodyMap.Leg leg : BodyMap.of(source).legs()) {
            for (int v : new int[] {leg.foot(), leg.toe(), leg.toeTip()}) {
                if (v >= 0 && targetOf.applyAsInt(v) >= 0) {
                    feet.add(new int[] {v, targetOf.applyAsInt(v)});
                }
            }
        }
        return feet;
    }

    /** The longest tree path from {@code pelvis} down to a leg's foot (0 without feet below it). */
    static double legLength(Skeleton s, int pelvis) {
        double longest = 0;
        for (BodyMap.Leg leg : BodyMap.of(s).legs()) {
            double length = leg.foot() >= 0 ? s.pathLengthDown(pelvis, leg.foot()) : Double.NaN;
            if (length > longest) {
                longest = length;
            }
        }
        return longest;
    }

    /**
     * The factor applied to the translation of {@code joint} on one tree: 1 for {@link #COPY}; for
     * {@link #SCALE} the hip-height ratio in the clip's poses ({@link #hipRatioInPoses}), the source
     * posed by {@code source}'s frames, the target skeleton by the rows {@code targetValues} (the same
     * channels, non-root position channels already edited); where no sampled frame stands, the rest
     * poses' ratio {@link #factor(Skeleton, Skeleton, int, int)}.
     */
    public double factor(Motion source, Skeleton target, double[] targetValues, int upAxis, int joint) {
        if (this == COPY) {
            return 1.0;
        }
        double ratio = ratioInPoses(source, target, targetValues, upAxis, joint);
        return Double.isNaN(ratio) ? factor(source.skeleton(), target, upAxis, joint) : ratio;
    }

    /**
     * Whether {@code motion} stands along {@code upAxis} in its own poses: some sampled frame has
     * {@code joint} above the feet by half the leg length, so {@link #SCALE} does not fall back on the
     * rest poses.
     */
    public static boolean standsInPoses(Motion motion, int upAxis, int joint) {
        return !Double.isNaN(ratioInPoses(motion, motion.skeleton(), motion.values(), upAxis, joint));
    }

    private static double ratioInPoses(Motion source, Skeleton target, double[] targetValues, int upAxis, int joint) {
        Skeleton s = source.skeleton();
        ForwardKinematics sourceFk = new ForwardKinematics(s);
        ForwardKinematics targetFk = new ForwardKinematics(target);
        double[] sourceRow = new double[s.channelCount()];
        double[] targetRow = new double[s.channelCount()];
        return hipRatioInPoses(source.frameCount(), t -> {
            System.arraycopy(targetValues, t * targetRow.length, targetRow, 0, targetRow.length);
            return new double[][] {sourceFk.compute(source.copyFrame(t, sourceRow)).positions(),
                targetFk.compute(targetRow).positions()};
        }, joint, joint, feet(s, v -> v), upAxis, upAxis, legLength(s, joint));
    }

    /**
     * The factor applied to the root translation: 1 for {@link #COPY}; for {@link #SCALE} the
     * rest poses' hip-height ratio. Fails when the source hip height is not positive (no meaningful ratio: the
     * up axis is probably another one).
     */
    public double factor(Skeleton source, Skeleton target, int upAxis) {
        return factor(source, target, upAxis, 0);
    }

    /** {@link #factor(Skeleton, Skeleton, int)} with the rest hip height of {@code joint} (the translated one). */
    public double factor(Skeleton source, Skeleton target, int upAxis, int joint) {
        if (this == COPY) {
            return 1.0;
        }
        double before = hipHeight(source, upAxis, joint);
        double after = hipHeight(target, upAxis, joint);
        if (!(before > 0)) {
            throw new NoHipHeight(source.name(joint) + " is not above the lowest point of the rest pose along "
                    + "xyz".charAt(upAxis) + " (hip height " + before + ")", standingAxis(source, upAxis, joint));
        }
        return after / before;
    }

    /** {@link #SCALE} on a source whose hip height is not positive: no meaningful ratio. */
    public static final class NoHipHeight extends IllegalArgumentException {
        private static final long serialVersionUID = 1L;

        private final int standingAxis;

        NoHipHeight(String message, int standingAxis) {
            super(message);
            this.standingAxis = standingAxis;
        }

        /** The axis the rest pose stands along ({@link #standingAxis(Skeleton, int, int)}), or −1. */
        public int standingAxis() {
            return standingAxis;
        }
    }

    /**
     * Scales the root position channels of the rows {@code values} (row after row, changed in place)
     * by {@code factor}, vertical about 0 and horizontal about frame 0's value. Every root of the
     * forest is treated.
     */
    public static void scaleRootChannels(Skeleton skeleton, double[] values, int frameCount, int upAxis,
            double factor) {
        scaleRootChannels(skeleton, values, frameCount, upAxis, factor, 0);
    }

    /**
     * {@link #scaleRootChannels(Skeleton, double[], int, int, double)} where the translation is on
     * {@code joint} ({@link #translatedJoint}): its position channels are scaled instead when it is
     * not a root.
     */
    public static void scaleRootChannels(Skeleton skeleton, double[] values, int frameCount, int upAxis,
            double factor, int joint) {
        if (factor == 1.0 || frameCount == 0) {
            return;
        }
        int width = skeleton.channelCount();
        for (int v = 0; v < skeleton.vertexCount(); v++) {
            if (skeleton.parent(joint) < 0 ? skeleton.parent(v) >= 0 : v != joint) {
                continue;
            }
            int start = skeleton.channelStart(v);
            for (int k = 0; k < skeleton.channelCount(v); k++) {
                Channel c = skeleton.channel(v, k);
                if (c.isRotation()) {
                    continue;
                }
                int column = start + k;
                double anchor = c.axis() == upAxis ? 0.0 : values[column];
                for (int t = 0; t < frameCount; t++) {
                    int i = t * width + column;
                    values[i] = anchor + factor * (values[i] - anchor);
                }
            }
        }
    }
}
