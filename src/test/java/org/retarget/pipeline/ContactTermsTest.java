package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.SharedBvhData;
import org.retarget.dgp.DynDgp;
import org.retarget.dgp.FrameInstance;
import org.retarget.dgp.InterFrame;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.MorphologySpec;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

class ContactTermsTest {
    private static Motion demo() {
        return BvhReader.read(Path.of("testdata/demo_contact.bvh")).motion();
    }

    private static Skeleton longerArms(Motion m) {
        return Morphology.identity(m.skeleton()).scaled(List.of(MorphologySpec.parse("arms=1.2"))).target();
    }

    @Test
    void thePairsRunFromOneHandToTheOtherOrToTheHead() {
        Motion m = demo();
        Skeleton s = m.skeleton();
        DynDgp dgp = DynDgp.of(s, longerArms(m), 0.1 * s.height(), InterFrame.POSITION);
        ContactTerms contacts = ContactTerms.of(dgp, dgp.target(), 300, m, null);
        FrameInstance terms = dgp.firstFrame(ForwardKinematics.positionsOfAllFrames(m.frames(0, 1)));
        int[] part = ContactTerms.parts(s);
        int[] pairs = contacts.pairs();
        assertTrue(pairs.length > 10, "hand-hand and hand-head pairs: " + pairs.length);
        for (int e : pairs) {
            int a = part[terms.pairA()[e]];
            int b = part[terms.pairB()[e]];
            assertTrue(a != b && a != 0 && b != 0, s.name(terms.pairA()[e]) + " - " + s.name(terms.pairB()[e]));
            assertTrue(s.parent(terms.pairA()[e]) != terms.pairB()[e] && s.parent(terms.pairB()[e]) != terms.pairA()[e],
                    "no bone");
        }
    }

    /**
     * Frame by frame, each contact pair's weight and target are those of c_t = the blurred maximum of
     * c(d) over the whole clip (read ahead through the ring), every other pair is the paper's.
     */
    @Test
    void eachFrameHasTheBlurredMaximumOfTheClipsCloseness() {
        int window = eachFrameHasTheBlurredMaximumOfTheClipsCloseness(demo(), 1000);
        assertEquals(24, window, "0.2 s at 120 fps");
    }

    /** At 2 frames per second the window is 0 frames: c_t is c(d) of frame t itself. */
    @Test
    void aClipAtTwoFramesPerSecondHasTheClosenessOfEachFrame() {
        Motion m = demo();
        int every = 60;
        int frames = (m.frameCount() + every - 1) / every;
        int channels = m.skeleton().channelCount();
        double[] values = new double[frames * channels];
        for (int f = 0; f < frames; f++) {
            System.arraycopy(m.frame(f * every), 0, values, f * channels, channels);
        }
        Motion slow = Motion.ofOwned(m.skeleton(), every * m.frameTimeSeconds(), frames, values);
        assertEquals(0, eachFrameHasTheBlurredMaximumOfTheClipsCloseness(slow, 10));
    }

    /** The check of the test above on {@code m}; returns the window W in frames. */
    private static int eachFrameHasTheBlurredMaximumOfTheClipsCloseness(Motion m, int minBoosted) {
        Skeleton s = m.skeleton();
        double delta = 0.1 * s.height();
        DynDgp dgp = DynDgp.of(s, longerArms(m), delta, InterFrame.POSITION);
        double gain = 300;
        ContactTerms contacts = ContactTerms.of(dgp, dgp.target(), gain, m, null);
        int[] pairs = contacts.pairs();
        int frames = m.frameCount();
        int window = (int) Math.round(ContactTerms.WINDOW_SECONDS / m.frameTimeSeconds());
        double[] x = ForwardKinematics.positionsOfAllFrames(m);
        int stride = 3 * s.vertexCount();
        FrameInstance first = dgp.firstFrame(java.util.Arrays.copyOf(x, stride));
        double[][] expected = new double[pairs.length][];
        for (int i = 0; i < pairs.length; i++) {
            double[] c = new double[frames];
            for (int t = 0; t < frames; t++) {
                double[] pose = java.util.Arrays.copyOfRange(x, t * stride, (t + 1) * stride);
                c[t] = contacts.closeness(ForwardKinematics.distance(pose, first.pairA()[pairs[i]], first.pairB()[pairs[i]]));
            }
            expected[i] = window == 0 ? c : ClipFloor.blurredMaximum(c, window);
        }
        int boosted = 0;
        for (int t = 0; t < frames; t++) {
            double[] pose = java.util.Arrays.copyOfRange(x, t * stride, (t + 1) * stride);
            FrameInstance terms = dgp.firstFrame(pose);
            FrameInstance with = contacts.applyTo(terms, t);
            assertSame(terms.pairA(), with.pairA());
            int k = 0;
            for (int e = 0; e < terms.pairCount(); e++) {
                boolean contact = k < pairs.length && pairs[k] == e;
                double g = contact ? contacts.share(k) : 0;
                double c = contact ? expected[k++][t] : 0;
                double r = dgp.pathRatio(e);
                double d = terms.pairTarget()[e] / r;
                assertEquals(terms.pairPriority()[e] * (1 + gain * g * c), with.pairPriority()[e], 1e-9, "frame " + t);
                assertEquals((r + (1 - r) * c) * d, with.pairTarget()[e], 1e-9 * s.height(), "frame " + t);
                boosted += c > 0.5 ? 1 : 0;
            }
        }
        assertTrue(boosted > minBoosted, "the demo's hands meet: " + boosted + " pair-frames with c > 1/2");
        int[] part = ContactTerms.parts(s);
        int tops = 0;
        for (int i = 0; i < pairs.length; i++) {
            int a = first.pairA()[pairs[i]];
            int b = first.pairB()[pairs[i]];
            boolean top = part[s.parent(a)] != part[a] && part[s.parent(b)] != part[b];
            boolean atHead = part[a] < 0 || part[b] < 0;
            tops += top ? 1 : 0;
            assertEquals(top ? ContactTerms.TOP_SHARE : atHead ? Math.sqrt(3) : 1, contacts.share(i), 1e-15,
                    s.name(a) + " - " + s.name(b) + ": a CMU hand has six vertices, 36 pairs between the hands,"
                    + " 12 to the head (Head and its end site), (36/12)^1/2 each; the wrists' and wrist-head pairs 2");
        }
        assertEquals(3, tops, "the wrists, each wrist and the head joint");
        assertThrows(IllegalStateException.class, () -> contacts.applyTo(dgp.firstFrame(java.util.Arrays.copyOf(x, stride)), 3));
        return window;
    }

    /**
     * Between the hands a part pair of n ≤ 36 pairs gains the full weight per pair; at the head a hand
     * of few vertices gains more per pair, (36/n)^½ up to 3; from 36 pairs on each gains 36/n.
     */
    @Test
    void aFewVertexHandGainsMorePerPairAtTheHead() {
        assertEquals(1, ContactTerms.share(false, false, 4));
        assertEquals(3, ContactTerms.share(false, true, 4), 1e-15, "a wrist and its end site at a head and its end site");
        assertEquals(ContactTerms.HEAD_SHARE_CAP, ContactTerms.share(false, true, 2), "capped");
        assertEquals(Math.sqrt(3), ContactTerms.share(false, true, 12), 1e-15, "a CMU hand at the head");
        assertEquals(1, ContactTerms.share(false, true, 36));
        assertEquals(36.0 / 42, ContactTerms.share(false, true, 42), 1e-15, "a hand of 21 vertices at the head");
        assertEquals(36.0 / 441, ContactTerms.share(false, false, 441), 1e-15, "two hands of 21 vertices");
        assertEquals(ContactTerms.TOP_SHARE, ContactTerms.share(true, true, 4));
        assertEquals(ContactTerms.TOP_SHARE, ContactTerms.share(true, false, 441));
    }

    @Test
    void closenessIsOneWithinDeltaAndZeroFromOneAndAHalfDelta() {
        Motion m = demo();
        Skeleton s = m.skeleton();
        DynDgp dgp = DynDgp.of(s, longerArms(m), 10, InterFrame.POSITION);
        ContactTerms contacts = ContactTerms.of(dgp, dgp.target(), 1, m, null);
        assertEquals(1, contacts.closeness(0));
        assertEquals(1, contacts.closeness(10));
        assertEquals(0.5, contacts.closeness(12.5), 1e-12);
        assertEquals(0, contacts.closeness(15));
        assertEquals(0, contacts.closeness(100));
        assertThrows(IllegalArgumentException.class, () -> ContactTerms.of(dgp, dgp.target(), 0, m, null));
    }

    /** A legs edit holds the arms and the head: no contact pair is left for the solve to change. */
    @Test
    void heldHandsHaveNoPairs() {
        Motion m = demo();
        Skeleton s = m.skeleton();
        Skeleton legs = Morphology.identity(s).scaled(List.of(MorphologySpec.parse("legs=0.8"))).target();
        DynDgp dgp = DynDgp.of(s, legs, 0.1 * s.height(), InterFrame.POSITION);
        assertEquals(0, ContactTerms.of(dgp, legs, 300, m, EditReach.heldJoints(s, legs)).pairs().length);
        assertTrue(ContactTerms.of(dgp, legs, 300, m, null).pairs().length > 10);
        FrameInstance terms = dgp.firstFrame(ForwardKinematics.positionsOfAllFrames(m.frames(0, 1)));
        assertSame(terms, ContactTerms.of(dgp, legs, 300, m, EditReach.heldJoints(s, legs)).applyTo(terms, 0));
    }

    /** End to end on the demo clip with longer arms: the hands' distances stay nearer the source's. */
    @Test
    void longerArmsKeepTheDemosContacts() {
        Motion m = demo();
        Morphology morph = Morphology.identity(m.skeleton()).scaled(List.of(MorphologySpec.parse("arms=1.2")));
        AngleTransfer transfer = AngleTransfer.of(RootTranslation.COPY, 1);
        DgpRun with = DistanceRetargeting.of(DgpSettings.defaults(), transfer).run(m, morph, i -> { });
        DgpRun without = DistanceRetargeting.of(DgpSettings.defaults().withContactWeight(0), transfer).run(m, morph,
                i -> { });
        double kept = handError(m, with.output());
        double before = handError(m, without.output());
        double transferred = handError(m, with.transfer());
        // measured: 0.04 % of height with, 0.58 % without, 2.36 % for the transfer
        assertTrue(kept < 0.25 * before && kept < 0.1 * transferred, kept + " " + before + " " + transferred);
        assertTrue(with.summary().residual() < with.summary().transferResidual(), with.summary().toString());
    }

    /**
     * A few-vertex hand at the head keeps the source's distance on longer arms: assimp's Boxing (a
     * wrist and its end site per hand, the head and its end site), frames 300–459 of 3,070 with the
     * left fist at the face on 46 frames, arms 1.2.
     */
    @Test
    void aFistAtTheFaceStaysThereOnLongerArms() {
        SharedBvhData.assumePresent();
        Motion m = SharedBvhData.motion("other/misc/assimp_Boxing_Toes.bvh").frames(300, 460);
        Morphology morph = Morphology.identity(m.skeleton()).scaled(List.of(MorphologySpec.parse("arms=1.2")));
        DgpRun run = DistanceRetargeting.of(DgpSettings.defaults(), AngleTransfer.of(RootTranslation.COPY, 1)).run(m, morph,
                i -> { });
        double kept = pairError(m, run.output(), "LeftWrist_End", "Head_End");
        double transferred = pairError(m, run.transfer(), "LeftWrist_End", "Head_End");
        // measured: 0.11 % of height against the transfer's 0.69; 0.27 with the share 1 of a CMU hand's pairs
        assertTrue(kept <= 0.25 * transferred, kept + " % of height against the transfer's " + transferred);
        assertTrue(run.summary().residual() < run.summary().transferResidual(), run.summary().toString());
    }

    /** Mean |d − d_source| over the frames the source has its wrists within 10 % of its height, in % of height. */
    private static double handError(Motion source, Motion output) {
        return pairError(source, output, "LeftHand", "RightHand");
    }

    /** Mean |d − d_source| of vertices a and b over the frames the source has them within 10 % of its height, % of height. */
    private static double pairError(Motion source, Motion output, String a, String b) {
        Skeleton s = source.skeleton();
        int left = s.indexOf(a);
        int right = s.indexOf(b);
        double[] x = ForwardKinematics.positionsOfAllFrames(source);
        double[] y = ForwardKinematics.positionsOfAllFrames(output);
        int stride = 3 * s.vertexCount();
        double sum = 0;
        int count = 0;
        for (int t = 0; t < source.frameCount(); t++) {
            double ds = distance(x, t * stride, left, right);
            if (ds < 0.1 * s.height()) {
                sum += Math.abs(distance(y, t * stride, left, right) - ds);
                count++;
            }
        }
        return 100 * sum / count / s.height();
    }

    private static double distance(double[] x, int at, int a, int b) {
        double sum = 0;
        for (int c = 0; c < 3; c++) {
            double d = x[at + 3 * a + c] - x[at + 3 * b + c];
            sum += d * d;
        }
        return Math.sqrt(sum);
    }
}
