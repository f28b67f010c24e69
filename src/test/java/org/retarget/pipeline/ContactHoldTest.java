package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.SharedBvhData;
import org.retarget.skeleton.BodyMap;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.MorphologySpec;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

class ContactHoldTest {
    private static Motion demo() {
        return BvhReader.read(Path.of("testdata/demo_contact.bvh")).motion();
    }

    private static Skeleton edited(Motion m, String spec) {
        return Morphology.identity(m.skeleton()).scaled(List.of(MorphologySpec.parse(spec))).target();
    }

    private static int[] chest(Motion m, String spec) {
        Skeleton t = edited(m, spec);
        return ContactHold.chestJoints(m.skeleton(), t, EditReach.heldJoints(m.skeleton(), t),
                EditReach.worldHeldJoints(m.skeleton(), t));
    }

    @Test
    void onASpineEditTheChestIsTheJointTheArmsAndTheNeckHangFrom() {
        Motion m = demo();
        Skeleton s = m.skeleton();
        int[] chest = chest(m, "spine=1.2");
        assertNotNull(chest);
        assertEquals(List.of("Spine1"), Arrays.stream(chest).mapToObj(s::name).toList());
        // a limb edit world-holds nothing: the contacts are the pairs' business
        assertNull(chest(m, "shoulders=0.7"));
        assertNull(chest(m, "arms=1.2"));
    }

    /** h_t is 1 exactly where some hand pair is within Δ, 0 where none is near for the whole envelope, between elsewhere. */
    @Test
    void theFractionIsOneWhereAHandPairIsWithinDeltaAndFadesAway() {
        Motion m = demo();
        Skeleton s = m.skeleton();
        double delta = 0.1 * s.height();
        int[] part = ContactTerms.parts(s);
        ContactHold.ContactFrames frames = ContactHold.frames(m, part, delta);
        assertNotNull(frames);
        double[] h = frames.fraction();
        ForwardKinematics fk = new ForwardKinematics(s);
        double[] nearest = new double[m.frameCount()];
        for (int t = 0; t < m.frameCount(); t++) {
            double[] x = fk.compute(m.frame(t)).positions();
            nearest[t] = Double.POSITIVE_INFINITY;
            for (int a = 0; a < part.length; a++) {
                for (int b = 0; b < part.length; b++) {
                    if (part[a] != part[b] && part[a] > 0 && part[b] != 0) {
                        nearest[t] = Math.min(nearest[t], ForwardKinematics.distance(x, a, b));
                    }
                }
            }
        }
        // W = 24 frames at 120 fps, σ = 12, the envelope and the blur ±36 frames
        int reach = 72;
        int ones = 0;
        int zeros = 0;
        for (int t = 0; t < m.frameCount(); t++) {
            assertTrue(h[t] >= 0 && h[t] <= 1, "frame " + t + ": " + h[t]);
            if (nearest[t] <= delta) {
                assertEquals(1.0, h[t], 0.0, "frame " + t + " has a pair within Δ");
                ones++;
            }
            boolean farAround = true;
            for (int u = Math.max(0, t - reach); u <= Math.min(m.frameCount() - 1, t + reach); u++) {
                farAround &= nearest[u] >= ContactTerms.FAR * delta;
            }
            if (farAround) {
                assertEquals(0.0, h[t], 0.0, "frame " + t);
                zeros++;
            }
        }
        assertTrue(ones > 100 && zeros > 50, ones + " frames within Δ, " + zeros + " far");
    }

    @Test
    void slerpRunsFromOneRotationToTheOtherTheShortWay() {
        double c = Math.cos(0.3);
        double[] a = {1, 0, 0, 0};
        double[] b = {-c, 0, 0, -Math.sin(0.3)};
        assertArrayEquals(a, ContactHold.slerp(a, b, 0), 1e-15);
        double[] half = ContactHold.slerp(a, b, 0.5);
        assertArrayEquals(new double[] {Math.cos(0.15), 0, 0, Math.sin(0.15)}, half, 1e-12);
        double[] end = ContactHold.slerp(a, b, 1);
        assertArrayEquals(new double[] {c, 0, 0, Math.sin(0.3)}, end, 1e-12);
    }

    /**
     * On a rig whose clavicles do not sit at the chest joint (Brekel's Jackson), a spine edit keeps
     * the wrists' distance exactly where the source's wrists are within Δ, as the transfer does;
     * without the contact terms (and so without the hold) the turned chest moves them apart.
     */
    @Test
    void aSpineEditKeepsTheSourcesWristDistanceWhereTheHandsAreClose() {
        Motion m = SharedBvhData.motion("other/brekel/Jackson.bvh");
        Morphology morphology = Morphology.identity(m.skeleton()).scaled(List.of(MorphologySpec.parse("spine=1.2")));
        DistanceRetargeting dgp = DistanceRetargeting.of(DgpSettings.defaults(), AngleTransfer.of(RootTranslation.COPY, 1));
        DgpRun run = dgp.run(m, morphology, i -> { });
        DgpRun without = DistanceRetargeting.of(DgpSettings.defaults().withContactWeight(0),
                AngleTransfer.of(RootTranslation.COPY, 1)).run(m, morphology, i -> { });
        assertTrue(run.summary().residual() <= run.summary().transferResidual(), run.summary().toString());
        List<BodyMap.Arm> arms = BodyMap.of(m.skeleton()).arms();
        int left = arms.get(0).hand();
        int right = arms.get(1).hand();
        double height = m.skeleton().height();
        ForwardKinematics sf = new ForwardKinematics(m.skeleton());
        ForwardKinematics of = new ForwardKinematics(run.output().skeleton());
        double worst = 0;
        double worstWithout = 0;
        int close = 0;
        for (int t = 0; t < m.frameCount(); t++) {
            double d = ForwardKinematics.distance(sf.compute(m.frame(t)).positions(), left, right);
            if (d <= 0.1 * height) {
                close++;
                worst = Math.max(worst, Math.abs(ForwardKinematics.distance(of.compute(run.output().frame(t)).positions(),
                        left, right) - d));
                worstWithout = Math.max(worstWithout, Math.abs(ForwardKinematics.distance(
                        of.compute(without.output().frame(t)).positions(), left, right) - d));
            }
        }
        assertTrue(close > 10, close + " frames with the wrists within Δ");
        assertTrue(worst < 1e-9 * height, "wrists off by " + worst / height + " of the height");
        assertTrue(worstWithout > 1e-4 * height, "without the hold " + worstWithout / height);
        // the held chest's angles stay on the transfer's branch: no rotation channel flips by 180° for a frame
        assertTrue(channelJumps(run.output()) <= channelJumps(run.transfer()),
                channelJumps(run.output()) + " jumps above 90° against the transfer's " + channelJumps(run.transfer()));
    }

    /** How many times a rotation channel changes by more than 90° (the values are radians) from one frame to the next. */
    private static int channelJumps(Motion m) {
        Skeleton s = m.skeleton();
        double[] v = m.values();
        int channels = s.channelCount();
        int jumps = 0;
        for (int j = 0; j < s.vertexCount(); j++) {
            for (int c : DeviationSmoothing.rotationColumns(s, j)) {
                for (int t = 1; t < m.frameCount(); t++) {
                    if (Math.abs(v[t * channels + c] - v[(t - 1) * channels + c]) > Math.PI / 2) {
                        jumps++;
                    }
                }
            }
        }
        return jumps;
    }

    /**
     * The clip floor spends its slack on the touching frames ({@link ClipFloor}): on a 30 fps clip
     * whose shoulders 0.7 solve is above the transfer's residual, the floored clip is at most the
     * transfer's and keeps the hands' distances closer to the source's than the floor that moves
     * every frame all the way to the transfer (no contact pairs, no floor solves): measured 0.30
     * against 1.39 % of the height on the wrists and the fingertips at the head (transfer 1.54 %).
     */
    @Test
    void theClipFloorSpendsItsSlackOnTheTouchingFrames() {
        Motion m = SharedBvhData.motion("other/misc/alpttex19_result_virtual_joints.bvh");
        Morphology morphology = Morphology.identity(m.skeleton()).scaled(List.of(MorphologySpec.parse("shoulders=0.7")));
        DgpSettings settings = DgpSettings.defaults();
        DgpRun[] runs = flooredAndNot(m, morphology);
        DgpRun run = runs[0];
        DgpRun unfloored = runs[1];
        Skeleton s = m.skeleton();
        org.retarget.dgp.DynDgp dgp = org.retarget.dgp.DynDgp.of(s, morphology.target(), settings.delta(s.height()),
                settings.interFrame());
        dgp = dgp.withAnchorWeight(settings.anchorWeight().resolve(dgp));
        double[] everyFrame = unfloored.output().values();
        assertTrue(ClipFloor.apply(everyFrame, run.transfer(), m, dgp, null, null, null, null) > 0);
        Motion allTheWay = Motion.ofOwned(morphology.target(), m.frameTimeSeconds(), m.frameCount(), everyFrame);
        double eased = contactError(m, run.output());
        double full = contactError(m, allTheWay);
        double transfer = contactError(m, run.transfer());
        assertTrue(eased < 0.3 * full && full < transfer, "contacts " + eased + " against " + full + " moved all the way,"
                + " transfer " + transfer);
    }

    /**
     * On a quadruped whose front paws are near its head on every frame, all 0.9 then shoulders 0.7
     * solves above the transfer's residual; floored, the clip is at most the transfer's and the paws
     * keep within a tenth of the transfer's contact error, as the rows near contact are re-solved
     * ({@link FloorSolves#resolved}; measured 0.016, 0.05 while the floor's contact error summed every
     * hand–hand and hand–head pair; without the re-solve 0.15, the per-frame easing before 0.16, a
     * uniform easing 0.33, moved all the way 0.53).
     */
    @Test
    void aClipNearContactOnEveryFrameKeepsItsContactsThroughTheFloor() {
        Motion m = SharedBvhData.motion("other/quadruped_dog/rubtsov_mann_dog_D1_010_KAN01_002.bvh");
        Morphology morphology = Morphology.identity(m.skeleton())
                .scaled(List.of(MorphologySpec.parse("all=0.9"), MorphologySpec.parse("shoulders=0.7")));
        DgpRun run = flooredAndNot(m, morphology)[0];
        double dgp = contactError(m, run.output());
        double transfer = contactError(m, run.transfer());
        assertTrue(dgp < 0.1 * transfer, "contacts " + dgp + " against the transfer's " + transfer);
    }

    /**
     * The defaults' run of {@code m} onto {@code morphology} and the same without the clip floor;
     * checks that the floor has something to do (the unfloored residual above the transfer's) and
     * that the floored clip is at most the transfer's.
     */
    private static DgpRun[] flooredAndNot(Motion m, Morphology morphology) {
        DgpSettings settings = DgpSettings.defaults();
        DgpRun run = DistanceRetargeting.of(settings, AngleTransfer.of(RootTranslation.COPY, 1)).run(m, morphology, i -> { });
        DgpRun unfloored = DistanceRetargeting.of(settings.withClipFloor(false), AngleTransfer.of(RootTranslation.COPY, 1))
                .run(m, morphology, i -> { });
        assertTrue(unfloored.summary().residual() > unfloored.summary().transferResidual(), unfloored.summary().toString());
        assertTrue(run.summary().residual() <= run.summary().transferResidual(), run.summary().toString());
        return new DgpRun[] {run, unfloored};
    }

    /** Mean |d' − d| / height of the hands' contact pairs (the wrists, each fingertip with the head top), over the frames the source has them within 0.1 × height. */
    static double contactError(Motion source, Motion out) {
        int[][] pairs = BodyMap.of(source.skeleton()).handContactPairs();
        double height = source.skeleton().height();
        ForwardKinematics sf = new ForwardKinematics(source.skeleton());
        ForwardKinematics of = new ForwardKinematics(out.skeleton());
        double sum = 0;
        int count = 0;
        for (int t = 0; t < source.frameCount(); t++) {
            double[] x = sf.compute(source.frame(t)).positions();
            double[] y = of.compute(out.frame(t)).positions();
            for (int[] p : pairs) {
                double d = ForwardKinematics.distance(x, p[0], p[1]);
                if (d < 0.1 * height) {
                    sum += Math.abs(ForwardKinematics.distance(y, p[0], p[1]) - d);
                    count++;
                }
            }
        }
        assertTrue(count > 0, "frames with contacts");
        return sum / count / height;
    }
}
