package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.SharedBvhData;
import org.retarget.skeleton.Channel;
import org.retarget.skeleton.Correspondence;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * A clip retargeted onto its own skeleton disguised as another rig — every joint renamed into
 * another scheme ({@code LeftForeArm → DEF_ForeArm_l}), the arms' rest pose turned 40° about the
 * forward axis (T-pose → A-pose), every rotation-channel order changed, offsets × 0.01 — must give
 * back the clip's joint positions × 0.01, with the cross-rig transfer and with dgp.
 */
class CrossRigInvarianceTest {
    private static final int FRAMES = 240;
    private static final double UNITS = 0.01;
    private static final double ARM_DEGREES = 40;

    static Stream<Arguments> clips() {
        return Stream.of(Arguments.of("cmu/13_26_gzcommon.bvh"), Arguments.of("cmu/05_20.bvh"),
                Arguments.of("cmu/variants/131_01_max.bvh"), Arguments.of("other/accad/accad_Male1_A5_PickUpBox.bvh"));
    }

    @ParameterizedTest
    @MethodSource("clips")
    void disguisedOwnRigReproducesThePositions(String file) {
        Path path = SharedBvhData.file(file);
        Motion clip = firstFrames(BvhReader.read(path).motion(), FRAMES);
        Skeleton source = clip.skeleton();
        Skeleton disguised = disguise(source);

        Correspondence map = Correspondence.automatic(source, disguised);
        for (int v = 0; v < source.vertexCount(); v++) {
            assertEquals(v, map.sourceOf(v), disguised.name(v) + ": " + map.reason(v));
        }
        Morphology onto = Morphology.onto(map);
        Motion transfer = AngleTransfer.of(RootTranslation.COPY, 1).transfer(clip, onto);
        assertScaledCopy(clip, transfer, "transfer");
        Motion dgp = DistanceRetargeting.of(DgpSettings.defaults(), AngleTransfer.of(RootTranslation.COPY, 1))
                .run(clip, onto, done -> { }).output();
        assertScaledCopy(clip, dgp, "dgp");
    }

    /** The same onto the disguise turned z-up (y → z, z → −y), with the character's up axis z. */
    @org.junit.jupiter.api.Test
    void disguisedZUpRigWithTargetUpAxisZ() {
        Path path = SharedBvhData.file("cmu/12_01.bvh");
        Motion clip = firstFrames(BvhReader.read(path).motion(), 120);
        Skeleton zUp = zUp(disguise(clip.skeleton()));
        Morphology onto = Morphology.onto(Correspondence.automatic(clip.skeleton(), zUp));
        AngleTransfer transfer = AngleTransfer.of(RootTranslation.COPY, 1).acrossRigs(RootTranslation.SCALE, 2);
        double[] a = ForwardKinematics.positionsOfAllFrames(clip);
        for (int i = 0; i < a.length; i += 3) {
            double y = a[i + 1];
            a[i + 1] = -a[i + 2];
            a[i + 2] = y;
        }
        assertScaledCopy(a, transfer.transfer(clip, onto), "transfer z-up");
        assertScaledCopy(a, DistanceRetargeting.of(DgpSettings.defaults(), transfer).run(clip, onto, done -> { })
                .output(), "dgp z-up");
    }

    private static Skeleton zUp(Skeleton s) {
        double[] o = s.offsets();
        for (int i = 0; i < o.length; i += 3) {
            double y = o[i + 1];
            o[i + 1] = -o[i + 2];
            o[i + 2] = y;
        }
        return s.withOffsets(o);
    }

    private static void assertScaledCopy(Motion clip, Motion out, String method) {
        assertTrue(Correspondence.sameTree(disguise(clip.skeleton()), out.skeleton()));
        assertEquals(clip.frameCount(), out.frameCount());
        assertScaledCopy(ForwardKinematics.positionsOfAllFrames(clip), out, method);
    }

    private static void assertScaledCopy(double[] a, Motion out, String method) {
        double[] b = ForwardKinematics.positionsOfAllFrames(out);
        double height = out.skeleton().height();
        double worst = 0;
        for (int i = 0; i < a.length; i++) {
            worst = Math.max(worst, Math.abs(UNITS * a[i] - b[i]));
        }
        assertTrue(worst <= 1e-6 * height, method + ": worst position error " + worst / height + " of height");
    }

    static Motion firstFrames(Motion m, int frames) {
        return m.frames(0, Math.min(frames, m.frameCount()));
    }

    /** The skeleton as another rig would have it (see the class comment). */
    static Skeleton disguise(Skeleton s) {
        Skeleton.Builder b = Skeleton.builder();
        int n = s.vertexCount();
        double[] turn = new double[n];
        for (int v = 0; v < n; v++) {
            int p = s.parent(v);
            turn[v] = p < 0 ? 0 : turn[p];
            if (p >= 0 && isUpperArm(s, p)) {
                // everything below the upper arm joint turns with the arm: left down (−), right down (+)
                turn[v] = s.name(p).startsWith("Left") || s.name(p).startsWith("l") ? -ARM_DEGREES : ARM_DEGREES;
            }
            double angle = Math.toRadians(turn[v]);
            double x = s.offset(v, 0);
            double y = s.offset(v, 1);
            double ox = UNITS * (Math.cos(angle) * x - Math.sin(angle) * y);
            double oy = UNITS * (Math.sin(angle) * x + Math.cos(angle) * y);
            double oz = UNITS * s.offset(v, 2);
            if (s.isEndSite(v)) {
                b.addEndSite(p, ox, oy, oz);
            } else {
                b.addJoint(rename(s.name(v)), p, ox, oy, oz, reorder(s.channels(v)));
            }
        }
        return b.build();
    }

    private static boolean isUpperArm(Skeleton s, int v) {
        String name = s.name(v);
        return name.equals("LeftArm") || name.equals("RightArm");
    }

    /** LeftForeArm → DEF_ForeArm_l, LHipJoint → DEF_HipJoint_l, Hips → DEF_Hips. */
    static String rename(String name) {
        String side = "";
        String rest = name;
        if (name.startsWith("Left")) {
            side = "_l";
            rest = name.substring(4);
        } else if (name.startsWith("Right")) {
            side = "_r";
            rest = name.substring(5);
        } else if (name.matches("[LR][A-Z].*")) {
            side = name.charAt(0) == 'L' ? "_l" : "_r";
            rest = name.substring(1);
        }
        return "DEF_" + rest + side;
    }

    /** The rotation channels in another order (XYZ → YZX → ZXY → XZY → ZYX → YXZ → XYZ), positions kept. */
    static List<Channel> reorder(List<Channel> channels) {
        List<String> orders = List.of("XYZ", "YZX", "ZXY", "XZY", "ZYX", "YXZ");
        StringBuilder order = new StringBuilder();
        for (Channel c : channels) {
            if (c.isRotation()) {
                order.append((char) ('X' + c.axis()));
            }
        }
        int i = orders.indexOf(order.toString());
        List<Channel> out = new ArrayList<>();
        for (Channel c : channels) {
            if (!c.isRotation()) {
                out.add(c);
            }
        }
        if (i < 0) {
            for (Channel c : channels) {
                if (c.isRotation()) {
                    out.add(c);
                }
            }
            return out;
        }
        for (char axis : orders.get((i + 1) % orders.size()).toCharArray()) {
            out.add(Channel.fromBvhName(axis + "rotation"));
        }
        return out;
    }
}
