package org.retarget.demo;

import java.io.IOException;
import java.io.StringWriter;
import java.nio.file.Path;
import java.util.List;
import org.retarget.bvh.BvhWriter;
import org.retarget.files.AtomicFile;
import org.retarget.skeleton.Channel;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * Makes {@code testdata/demo_contact.bvh}: a hand-written CMU-like humanoid (CMU MotionBuilder joint
 * names, Y up, facing +z, the character's left at +x, ZYX channels, root with 6) and a 5 s, 120 fps
 * motion with self-contact: the hands meet palm to palm in front of the chest and rub, then both go
 * to the top of the head, fingertips meeting, then return. Shorter clavicles with plain angle
 * transfer visibly break both contacts.
 *
 * <p>The motion is defined by hand targets (wrist, fingertip and thumb-tip positions) at key times,
 * in the frame of the chest or of the head; between key times the world-space targets are blended
 * with smoothstep easing; every frame the arm angles are solved by a small damped-least-squares IK
 * ({@link ArmIk}) warm-started from the previous frame, so the angles move smoothly. The trunk sways
 * a little (spine twist, a nod, a bob of the hips). Everything is deterministic: running the
 * generator again writes the same bytes.
 *
 * <p>Usage: {@code scripts/make-demo [OUT.bvh]} (default {@code testdata/demo_contact.bvh}).
 */
public final class DemoClipGenerator {
    /** Frames per second of the clip. */
    public static final int FPS = 120;
    /** Length of the clip in seconds. */
    public static final double SECONDS = 5.0;
    /** Decimal places of the written angles (1e-4° moves a fingertip by less than 2e-5 units). */
    public static final int DECIMALS = 4;

    private static final List<Channel> ROOT = List.of(Channel.X_POSITION, Channel.Y_POSITION,
            Channel.Z_POSITION, Channel.Z_ROTATION, Channel.Y_ROTATION, Channel.X_ROTATION);
    private static final List<Channel> ZYX = List.of(Channel.Z_ROTATION, Channel.Y_ROTATION, Channel.X_ROTATION);
    /** Height of the hips above the ground: the toe joints touch y = 0 in the rest pose. */
    private static final double HIPS_HEIGHT = 16.9;

    /** The largest IK error of the last {@link #motion()} call, in units (for the make-demo report). */
    static double lastResidual;

    private DemoClipGenerator() {
    }

    public static void main(String[] args) throws IOException {
        Path out = Path.of(args.length > 0 ? args[0] : "testdata/demo_contact.bvh");
        String text = bvhText();
        AtomicFile.writeText(out, w -> w.write(text));
        System.err.printf("make-demo: wrote %s (%d frames, %.1f s, %d bytes; largest IK error %.2g units)%n", out,
                frameCount(), SECONDS, text.length(), lastResidual);
    }

    static int frameCount() {
        return (int) Math.round(SECONDS * FPS) + 1;
    }

    /** The clip as BVH text, exactly as written to the file. */
    public static String bvhText() throws IOException {
        StringWriter w = new StringWriter();
        BvhWriter.withDecimals(DECIMALS).write(motion(), w);
        return w.toString();
    }

    /**
     * The skeleton: CMU MotionBuilder names and layout (zero-offset LHipJoint, LowerBack, Neck,
     * LeftShoulder and LeftFingerBase joints as in the cgspeed files), offsets of our own in
     * CMU-like units (about 5.7 cm each; height 29.5). The clavicle is the offset of LeftArm.
     */
    public static Skeleton skeleton() {
        Skeleton.Builder b = Skeleton.builder();
        int hips = b.addJoint("Hips", -1, 0, 0, 0, ROOT);
        leg(b, hips, 1);
        leg(b, hips, -1);
        int lowerBack = b.addJoint("LowerBack", hips, 0, 0, 0, ZYX);
        int spine = b.addJoint("Spine", lowerBack, 0, 3.0, -0.1, ZYX);
        int spine1 = b.addJoint("Spine1", spine, 0, 3.0, 0, ZYX);
        int neck = b.addJoint("Neck", spine1, 0, 0, 0, ZYX);
        int neck1 = b.addJoint("Neck1", neck, 0, 2.0, 0.05, ZYX);
        int head = b.addJoint("Head", neck1, 0, 1.6, 0.15, ZYX);
        b.addEndSite(head, 0, 3.0, -0.1);
        arm(b, spine1, 1);
        arm(b, spine1, -1);
        return b.build();
    }

    private static void leg(Skeleton.Builder b, int hips, int side) {
        String s = side > 0 ? "Left" : "Right";
        int hipJoint = b.addJoint(side > 0 ? "LHipJoint" : "RHipJoint", hips, 0, 0, 0, ZYX);
        int upLeg = b.addJoint(s + "UpLeg", hipJoint, side * 1.5, -1.2, 0.6, ZYX);
        int leg = b.addJoint(s + "Leg", upLeg, side * 0.1, -7.3, 0, ZYX);
        int foot = b.addJoint(s + "Foot", leg, 0, -7.4, -0.1, ZYX);
        int toe = b.addJoint(s + "ToeBase", foot, side * 0.15, -1.0, 2.2, ZYX);
        b.addEndSite(toe, 0, 0, 1.1);
    }

    private static void arm(Skeleton.Builder b, int spine1, int side) {
        String s = side > 0 ? "Left" : "Right";
        int shoulder = b.addJoint(s + "Shoulder", spine1, 0, 0, 0, ZYX);
        int arm = b.addJoint(s + "Arm", shoulder, side * 3.2, 0.6, 0.2, ZYX);
        int foreArm = b.addJoint(s + "ForeArm", arm, side * 5.3, 0, 0, ZYX);
        int hand = b.addJoint(s + "Hand", foreArm, side * 4.5, 0, 0, ZYX);
        int fingerBase = b.addJoint(s + "FingerBase", hand, 0, 0, 0, ZYX);
        int index = b.addJoint(s + "HandIndex1", fingerBase, side * 0.8, 0, 0, ZYX);
        b.addEndSite(index, side * 0.7, 0, 0);
        int thumb = b.addJoint(side > 0 ? "LThumb" : "RThumb", hand, 0, 0, 0, ZYX);
        b.addEndSite(thumb, side * 0.5, 0, 0.5);
    }

    /** The whole clip on {@link #skeleton()}. */
    public static Motion motion() {
        Skeleton s = skeleton();
        int frames = frameCount();
        int c = s.channelCount();
        double[] values = new double[frames * c];
        ArmIk[] arms = {new ArmIk(s, 1), new ArmIk(s, -1)};
        double[] row = new double[c];
        restPose(s, row);
        ForwardKinematics fk = new ForwardKinematics(s);
        trunk(s, 0, row);
        fk.compute(row);
        HandTargets[] hands = {HandTargets.fromRest(s, fk, 1), HandTargets.fromRest(s, fk, -1)};
        Keys keys = keyPostures(s, arms, hands, row.clone());
        Schedule.Segment previous = null;
        for (int t = 0; t < frames; t++) {
            double time = (double) t / FPS;
            trunk(s, time, row);
            fk.compute(row);
            Schedule.Segment seg = Schedule.at(time);
            boolean hold = seg.blend() == 0 && seg.from() == seg.to() && seg.from() != Schedule.Pose.REST;
            for (int side = 0; side < 2; side++) {
                double[] from = keys.end(seg.from(), side);
                double[] to = hold ? keys.end(seg.from(), side) : keys.start(seg.to(), side);
                double u = hold ? 0 : seg.blend();
                if (hold) {
                    // contact holds: IK every frame, warm-started, pulled toward the hold's key postures
                    double[] start = keys.start(seg.from(), side);
                    double[] reference = lerp(start, from, seg.phase());
                    if (previous == null || previous.from() != seg.from() || previous.to() != seg.to()) {
                        arms[side].setAngles(row, start);
                    }
                    arms[side].solve(row, hands[side].at(time, fk), reference);
                } else if (seg.from() == Schedule.Pose.REST && seg.to() == Schedule.Pose.CLAP) {
                    // the approach to the clap: IK on the eased targets (the hands travel straight to
                    // each other instead of passing through), from and toward the eased key postures;
                    // elsewhere this would pass the upper arm through gimbal lock
                    double[] guess = lerp(from, to, u);
                    arms[side].setAngles(row, guess);
                    arms[side].solve(row, hands[side].at(time, fk), guess);
                } else {
                    // other transitions: eased interpolation of the key postures' angles
                    arms[side].setAngles(row, lerp(from, to, u));
                }
            }
            previous = seg;
            System.arraycopy(row, 0, values, t * c, c);
        }
        lastResidual = Math.max(arms[0].worstResidual(), arms[1].worstResidual());
        return Motion.ofOwned(s, 1.0 / FPS, frames, values);
    }

    private static double[] lerp(double[] a, double[] b, double u) {
        double[] out = new double[a.length];
        for (int k = 0; k < a.length; k++) {
            out[k] = a[k] + u * (b[k] - a[k]);
        }
        return out;
    }

    /** Arm angles of each key pose at the start and at the end of its hold, per side, in IK variable order. */
    private record Keys(double[][][] start, double[][][] end) {
        double[] start(Schedule.Pose p, int side) {
            return start[p.ordinal()][side];
        }

        double[] end(Schedule.Pose p, int side) {
            return end[p.ordinal()][side];
        }
    }

    /**
     * Natural arm angles for each key pose: IK from a hand-chosen guess (left arm, degrees; the
     * right arm mirrored: Z and Y negated), pulled toward the guess, at the start of the pose's
     * hold; then at its end, starting from the start's solution.
     */
    private static Keys keyPostures(Skeleton s, ArmIk[] arms, HandTargets[] hands, double[] restRow) {
        double[][] guesses = {
            null,
            {0, 0, -67, -37, 0, -110, 0, 0, 0},
            {0, 0, 51, -15, 0, -120, 0, 0, 0},
            {0, 0, -40, -10, 0, -20, 0, 0, 0},
        };
        double[] startTimes = {0, Schedule.TIMES[1], Schedule.TIMES[3], Schedule.TIMES[5]};
        double[] endTimes = {0, Schedule.TIMES[2] - 1e-9, Schedule.TIMES[4] - 1e-9, Schedule.TIMES[5]};
        int poses = Schedule.Pose.values().length;
        double[][][] start = new double[poses][2][];
        double[][][] end = new double[poses][2][];
        ForwardKinematics fk = new ForwardKinematics(s);
        for (Schedule.Pose p : Schedule.Pose.values()) {
            int i = p.ordinal();
            for (int side = 0; side < 2; side++) {
                double[] row = restRow.clone();
                if (guesses[i] != null) {
                    double[] guess = new double[9];
                    for (int k = 0; k < 9; k++) {
                        boolean mirrored = side == 1 && k != 4 && k != 8;
                        guess[k] = Math.toRadians(mirrored ? -guesses[i][k] : guesses[i][k]);
                    }
                    arms[side].setAngles(row, guess);
                    trunk(s, startTimes[i], row);
                    fk.compute(row);
                    arms[side].solve(row, hands[side].at(startTimes[i], fk), guess);
                }
                start[i][side] = arms[side].angles(row);
                if (guesses[i] != null) {
                    trunk(s, endTimes[i], row);
                    fk.compute(row);
                    arms[side].solve(row, hands[side].at(endTimes[i], fk), start[i][side]);
                }
                end[i][side] = arms[side].angles(row);
            }
        }
        return new Keys(start, end);
    }

    /** Arms hanging at the sides, elbows slightly bent; everything else zero. */
    static void restPose(Skeleton s, double[] row) {
        for (int side : new int[] {1, -1}) {
            String p = side > 0 ? "Left" : "Right";
            row[s.channelStart(s.indexOf(p + "Arm"))] = Math.toRadians(-side * 78);
            row[s.channelStart(s.indexOf(p + "ForeArm")) + 1] = Math.toRadians(-side * 12);
        }
    }

    /** Prescribed trunk motion: hips position with a slight bob, a slow spine twist and a small nod. */
    static void trunk(Skeleton s, double time, double[] row) {
        row[0] = 0;
        row[1] = HIPS_HEIGHT + 0.08 * Math.sin(2 * Math.PI * time / 2.5);
        row[2] = 0;
        int spine = s.channelStart(s.indexOf("Spine"));
        row[spine + 1] = Math.toRadians(4 * Math.sin(2 * Math.PI * time / 5));
        row[spine + 2] = Math.toRadians(3 * Math.sin(2 * Math.PI * time / 2.5));
        int neck1 = s.channelStart(s.indexOf("Neck1"));
        row[neck1 + 2] = Math.toRadians(5 * Math.sin(2 * Math.PI * time / 5 + 1));
    }

}
