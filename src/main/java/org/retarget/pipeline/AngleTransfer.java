package org.retarget.pipeline;

import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * The paper's baseline, <em>angle transfer</em> (Section V, the comparison of Figs. 3–5): the
 * original Euler angles of every frame, unchanged, on the target skeleton. Contacts are not kept:
 * that is what the distance-based method is for.
 *
 * <p>Two things besides the rotations move along:
 * <ul>
 * <li>the root's position channels, per {@link RootTranslation}; where the clip's translation is on
 *     a joint below a still root ({@link RootTranslation#translatedJoint}: a {@code Hips} below
 *     Bandai Namco's {@code joint_Root}), that joint's, whatever an edit does to its OFFSET (a
 *     {@code spine} edit does not lift the clip off the floor);</li>
 * <li>position channels of the other <em>non-root</em> joints (6 channels on every joint: Perception
 *     Neuron, mocopi, Blender exports). They replace the OFFSET (see {@code ForwardKinematics}), so
 *     they are the bone; each is scaled by {@link Morphology#factor(int)} of its joint, the length
 *     ratio of its bone, so that the edit shows in the output. A joint whose channels were read as
 *     added to the OFFSET ({@link Skeleton#positionsAddedToOffset}, MakeHuman's about 0) has the
 *     translation {@code t = o + p}: it becomes {@code o' + f · p} on the target's OFFSET
 *     {@code o'}, its bone the target's and the added amount scaled with it.</li>
 * </ul>
 * With the identity morphology and {@link RootTranslation#COPY} the output equals the input value
 * for value.
 *
 * <p>Onto another rig ({@link Morphology#acrossRigs()}) the angles mean nothing on the other tree:
 * the transfer is then the world-space {@link PoseTransfer}, with its own root treatment (by default
 * the pelvis-height ratio: the rigs' units usually differ) and the character's up axis.
 */
public final class AngleTransfer implements Retargeter {
    private final RootTranslation rootTranslation;
    private final int upAxis;
    private final RootTranslation crossRigRootTranslation;
    private final int targetUpAxis;

    private AngleTransfer(RootTranslation rootTranslation, int upAxis, RootTranslation crossRigRootTranslation,
            int targetUpAxis) {
        this.rootTranslation = rootTranslation;
        this.upAxis = upAxis;
        this.crossRigRootTranslation = crossRigRootTranslation;
        this.targetUpAxis = targetUpAxis;
    }

    /**
     * Angle transfer with the given root treatment; {@code upAxis} 0, 1, 2 for x, y, z. Onto another
     * rig: the pelvis-height ratio, the character's up axis y.
     */
    public static AngleTransfer of(RootTranslation rootTranslation, int upAxis) {
        checkAxis(upAxis);
        return new AngleTransfer(rootTranslation, upAxis, RootTranslation.SCALE, 1);
    }

    /** This transfer with the root treatment and the character's up axis for runs onto another rig. */
    public AngleTransfer acrossRigs(RootTranslation rootTranslation, int targetUpAxis) {
        checkAxis(targetUpAxis);
        return new AngleTransfer(this.rootTranslation, upAxis, rootTranslation, targetUpAxis);
    }

    private static void checkAxis(int axis) {
        if (axis < 0 || axis > 2) {
            throw new IllegalArgumentException("up axis must be 0, 1 or 2, was " + axis);
        }
    }

    /** The world-space transfer onto another rig along {@code morphology}'s correspondence. */
    public PoseTransfer poseTransfer(Morphology morphology) {
        return PoseTransfer.of(morphology.correspondence(), crossRigRootTranslation, upAxis, targetUpAxis);
    }

    /** The character's up axis onto another rig: 0, 1, 2 for x, y, z. */
    public int targetUpAxis() {
        return targetUpAxis;
    }

    /** The up axis: 0, 1, 2 for x, y, z. */
    public int upAxis() {
        return upAxis;
    }

    @Override
    public Retargeted retarget(Motion source, Morphology morphology) {
        return Retargeted.of(transfer(source, morphology));
    }

    /** The motion with the source's channel values on {@code morphology.target()}. */
    public Motion transfer(Motion source, Morphology morphology) {
        if (morphology.acrossRigs()) {
            return poseTransfer(morphology).transfer(source);
        }
        Skeleton from = morphology.source();
        Skeleton to = morphology.target();
        if (!from.sameTopology(source.skeleton())) {
            throw new IllegalArgumentException("the morphology was made for another skeleton");
        }
        double[] values = source.values();
        int frames = source.frameCount();
        int width = from.channelCount();
        int translated = RootTranslation.translatedJoint(from, values, frames);
        Skeleton read = source.skeleton();
        for (int v = 0; v < from.vertexCount(); v++) {
            double f = morphology.factor(v);
            boolean added = read.positionsAddedToOffset(v);
            if (from.parent(v) < 0 || v == translated || f == 1.0 && (!added || sameOffset(read, to, v))) {
                continue;
            }
            int start = from.channelStart(v);
            for (int k = 0; k < from.channelCount(v); k++) {
                if (from.channel(v, k).isRotation()) {
                    continue;
                }
                int a = from.channel(v, k).axis();
                for (int t = 0; t < frames; t++) {
                    int i = t * width + start + k;
                    values[i] = added ? to.offset(v, a) + f * (values[i] - read.offset(v, a)) : f * values[i];
                }
            }
        }
        RootTranslation.scaleRootChannels(from, values, frames, upAxis,
                rootTranslation.factor(source, to, values, upAxis, translated), translated);
        return Motion.ofOwned(to, source.frameTimeSeconds(), frames, values);
    }

    private static boolean sameOffset(Skeleton a, Skeleton b, int v) {
        for (int axis = 0; axis < 3; axis++) {
            if (Double.doubleToRawLongBits(a.offset(v, axis)) != Double.doubleToRawLongBits(b.offset(v, axis))) {
                return false;
            }
        }
        return true;
    }
}
