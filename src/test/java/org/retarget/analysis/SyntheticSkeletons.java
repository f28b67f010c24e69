package org.retarget.analysis;

import java.util.List;
import org.retarget.skeleton.Channel;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * A small humanoid whose hands meet in front of the chest when both upper arms turn by 120° about
 * the vertical axis: hand positions (±(1 + 2 cos θ), 3, −2 sin θ) relative to the hips, so the hands
 * are 2 + 4 cos θ apart.
 */
final class SyntheticSkeletons {
    static final List<Channel> ROOT = List.of(Channel.X_POSITION, Channel.Y_POSITION, Channel.Z_POSITION,
            Channel.Z_ROTATION, Channel.Y_ROTATION, Channel.X_ROTATION);
    static final List<Channel> ZYX = List.of(Channel.Z_ROTATION, Channel.Y_ROTATION, Channel.X_ROTATION);

    private SyntheticSkeletons() {
    }

    /** Arms of length 1 (clavicle-like offset {@code shoulder}) + 2; hands with tiny End Sites. */
    static Skeleton humanoid(double shoulder) {
        Skeleton.Builder b = Skeleton.builder();
        int hips = b.addJoint("Hips", -1, 0, 0, 0, ROOT);
        int lUp = b.addJoint("LeftUpLeg", hips, 0.5, 0, 0, ZYX);
        int lLeg = b.addJoint("LeftLeg", lUp, 0, -2, 0, ZYX);
        int lFoot = b.addJoint("LeftFoot", lLeg, 0, -2, 0, ZYX);
        b.addEndSite(lFoot, 0, 0, 0.5);
        int rUp = b.addJoint("RightUpLeg", hips, -0.5, 0, 0, ZYX);
        int rLeg = b.addJoint("RightLeg", rUp, 0, -2, 0, ZYX);
        int rFoot = b.addJoint("RightFoot", rLeg, 0, -2, 0, ZYX);
        b.addEndSite(rFoot, 0, 0, 0.5);
        int chest = b.addJoint("Chest", hips, 0, 3, 0, ZYX);
        int neck = b.addJoint("Neck", chest, 0, 1, 0, ZYX);
        int head = b.addJoint("Head", neck, 0, 0.5, 0, ZYX);
        b.addEndSite(head, 0, 0.5, 0);
        int lArm = b.addJoint("LeftArm", chest, shoulder, 0, 0, ZYX);
        int lHand = b.addJoint("LeftHand", lArm, 2, 0, 0, ZYX);
        b.addEndSite(lHand, 0.01, 0, 0);
        int rArm = b.addJoint("RightArm", chest, -shoulder, 0, 0, ZYX);
        int rHand = b.addJoint("RightHand", rArm, -2, 0, 0, ZYX);
        b.addEndSite(rHand, -0.01, 0, 0);
        return b.build();
    }

    /** Frames where the left upper arm turns by θ_t (degrees) about Y and the right one by −θ_t. */
    static Motion armsTurning(Skeleton s, double[] thetaDegrees) {
        int c = s.channelCount();
        double[] values = new double[thetaDegrees.length * c];
        int lArm = s.channelStart(s.indexOf("LeftArm")) + 1;
        int rArm = s.channelStart(s.indexOf("RightArm")) + 1;
        for (int t = 0; t < thetaDegrees.length; t++) {
            values[t * c + lArm] = Math.toRadians(thetaDegrees[t]);
            values[t * c + rArm] = -Math.toRadians(thetaDegrees[t]);
        }
        return Motion.ofOwned(s, 1.0 / 120, thetaDegrees.length, values);
    }
}
