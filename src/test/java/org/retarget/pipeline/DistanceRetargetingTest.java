package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.function.BiFunction;
import org.junit.jupiter.api.Test;
import org.retarget.analysis.ContactOptions;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.SharedBvhData;
import org.retarget.dgp.DynDgp;
import org.retarget.dgp.InterFrame;
import org.retarget.skeleton.Channel;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.MorphologySpec;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

class DistanceRetargetingTest {

    /** The retargeter of {@code settings} on one tree with {@code transfer} as its baseline, y up. */
    static DistanceRetargeting dgp(DgpSettings settings, BiFunction<Motion, Skeleton, Motion> transfer) {
        return DistanceRetargeting.of(settings, transfer, 1);
    }

    /** The retargeter of {@code settings} with {@link AngleTransfer}'s baseline. */
    static DistanceRetargeting dgp(DgpSettings settings, AngleTransfer transfer) {
        return DistanceRetargeting.of(settings, transfer);
    }

    /** {@code m}'s skeleton with the offsets of {@code target} (the same tree). */
    static Morphology onto(Motion m, Skeleton target) {
        return Morphology.identity(m.skeleton()).withOffsetsOf(target, "the target skeleton");
    }

    /** Angle transfer with the root translation copied. */
    static final BiFunction<Motion, Skeleton, Motion> COPY = Motion::onSkeleton;

    /** Angle transfer with the root translation multiplied by {@code factor}. */
    static BiFunction<Motion, Skeleton, Motion> scaledRoot(double factor) {
        return (m, s) -> {
            double[] values = m.values();
            int c = s.channelCount();
            for (int v = 0; v < s.vertexCount(); v++) {
                if (s.parent(v) < 0) {
                    for (int k = 0; k < s.channelCount(v); k++) {
                        if (!s.channel(v, k).isRotation()) {
                            for (int t = 0; t < m.frameCount(); t++) {
                                values[t * c + s.channelStart(v) + k] *= factor;
                            }
                        }
                    }
                }
            }
            return Motion.ofOwned(s, m.frameTimeSeconds(), m.frameCount(), values);
        };
    }

    static List<Path> cmuFiles() {
        return SharedBvhData.files("cmu");
    }

    static Skeleton scaled(Skeleton s, double factor) {
        double[] o = s.offsets();
        for (int v = 0; v < s.vertexCount(); v++) {
            if (s.parent(v) >= 0) {
                for (int a = 0; a < 3; a++) {
                    o[3 * v + a] *= factor;
                }
            }
        }
        return s.withOffsets(o);
    }

    /** Largest distance between the vertex positions of two motions over all frames. */
    static double largestDeviation(Motion a, Motion b, double factor, boolean rootRelative) {
        ForwardKinematics fa = new ForwardKinematics(a.skeleton());
        ForwardKinematics fb = new ForwardKinematics(b.skeleton());
        double worst = 0;
        for (int t = 0; t < a.frameCount(); t++) {
            double[] x = fa.compute(a.frame(t)).positions();
            double[] y = fb.compute(b.frame(t)).positions();
            for (int v = 0; v < a.skeleton().vertexCount(); v++) {
                for (int c = 0; c < 3; c++) {
                    double xr = rootRelative ? x[3 * v + c] - x[c] : x[3 * v + c];
                    double yr = rootRelative ? y[3 * v + c] - y[c] : y[3 * v + c];
                    worst = Math.max(worst, Math.abs(factor * xr - yr));
                }
            }
        }
        return worst;
    }

    @Test
    void identityReproducesEveryCmuFile() throws IOException {
        DistanceRetargeting dgp = dgp(DgpSettings.defaults(), COPY);
        int files = 0;
        for (Path p : cmuFiles()) {
            Motion m = BvhReader.read(p).motion();
            DgpRun run = dgp.run(m, onto(m, m.skeleton()), i -> { });
            double height = m.skeleton().height();
            double worst = largestDeviation(m, run.output(), 1, false);
            assertTrue(worst <= 1e-4 * height, p + ": deviates by " + worst + " (height " + height + ")");
            assertTrue(run.summary().residual() <= 1e-6, p + ": residual " + run.summary().residual());
            files++;
        }
        assertTrue(files >= 10, "expected the shared CMU files, found " + files);
    }

    @Test
    void uniformScaleKeepsTheAngles() {
        Motion m = motion("cmu/05_20.bvh").frames(0, 400);
        Skeleton target = scaled(m.skeleton(), 1.25);
        for (InterFrame mode : List.of(InterFrame.POSITION, InterFrame.DISTANCE)) {
            DgpRun run = dgp(DgpSettings.defaults().withInterFrame(mode), scaledRoot(1.25)).run(m, onto(m, target), i -> { });
            double height = m.skeleton().height();
            assertTrue(largestDeviation(m, run.output(), 1.25, true) <= 1e-9 * height, mode.toString());
            assertTrue(largestDeviation(m, run.output(), 1.25, false) <= 1e-9 * height, mode.toString());
        }
    }

    /**
     * {@code transfer} with every rotation channel below the root turned by {@code radians} (the
     * same on every frame): a baseline, and so a start, away from the answer.
     */
    static BiFunction<Motion, Skeleton, Motion> perturbed(BiFunction<Motion, Skeleton, Motion> transfer,
            double radians) {
        return (m, s) -> {
            Motion t = transfer.apply(m, s);
            double[] values = t.values();
            int c = s.channelCount();
            for (int v = 0; v < s.vertexCount(); v++) {
                for (int k = 0; k < s.channelCount(v) && s.parent(v) >= 0; k++) {
                    if (s.channel(v, k).isRotation()) {
                        for (int f = 0; f < t.frameCount(); f++) {
                            values[f * c + s.channelStart(v) + k] += radians;
                        }
                    }
                }
            }
            return Motion.ofOwned(s, t.frameTimeSeconds(), t.frameCount(), values);
        };
    }

    /**
     * The identity and uniform-scale oracles again, started 0.2 rad off in every joint below the
     * root (no planted feet and no posture terms: they hold vertices where the baseline puts them, here
     * off; no smoothing: the solves themselves): the solver recovers the answer's distances (the residual falls below 5 %
     * of the perturbed start's; measured 2-4 %) without bending bones or jittering.
     */
    @Test
    void identityAndUniformScaleAreRecoveredFromAPerturbedStart() {
        // from frame 1: frame 0 of the file is a T-pose, a jump away from the rest
        Motion m = motion("cmu/05_20.bvh").frames(1, 151);
        for (double factor : new double[] {1, 1.25}) {
            Skeleton target = scaled(m.skeleton(), factor);
            // (and every joint free: with the edit's reach a uniform scale holds every joint at the start)
            DgpSettings settings = DgpSettings.defaults().withFootWeight(0).withPostureWeight(0).withSmoothingFrames(0)
                    .withEditReach(false);
            DgpRun run = dgp(settings, perturbed(scaledRoot(factor), 0.2)).run(m, onto(m, target), i -> { });
            RunSummary s = run.summary();
            String label = "x" + factor + ": " + s + " frame residuals " + run.frames().residual(0) + " "
                    + run.frames().residual(1) + " " + run.frames().residual(75) + " " + run.frames().residual(149);
            assertTrue(s.iterations() > 2 * s.frames(), "it had to solve: " + label);
            assertTrue(s.transferResidual() > 0.05, "the start is off: " + label);
            assertTrue(s.residual() < 0.05 * s.transferResidual(), label);
            assertTrue(s.maxBoneLengthError() <= 1e-9 * target.height(), label);
            // every position of the answer scales by the factor, its accelerations too
            assertTrue(s.accelerationRatio() < 1.1 * factor, label);
        }
    }

    @Test
    void scaleAllWithScaledRootTranslationKeepsTheAnglesThroughTheRealEdits() {
        // what `retarget IN --scale all=1.25 --root-translation scale` runs
        Motion m = motion("cmu/13_26_gzcommon.bvh").frames(0, 400);
        Morphology morphology = Morphology.identity(m.skeleton()).scaled(List.of(MorphologySpec.parse("all=1.25")));
        DgpRun run = dgp(DgpSettings.defaults(), AngleTransfer.of(RootTranslation.SCALE, 1))
                .run(m, morphology, i -> { });
        double height = m.skeleton().height();
        assertTrue(largestDeviation(m, run.output(), 1.25, true) <= 1e-9 * height);
        assertTrue(run.summary().residual() < 1e-9, run.summary().toString());
        assertEquals(1.25, run.summary().accelerationRatio(), 1e-6); // every position scales
    }

    @Test
    void theLiteralUnscaledInterFrameDistanceBendsAUniformlyScaledMotion() {
        Motion m = motion("cmu/05_20.bvh").frames(0, 200);
        Skeleton target = scaled(m.skeleton(), 1.25);
        // every joint free and no clip floor: the inter-frame form alone
        DgpSettings settings = DgpSettings.defaults().withInterFrame(InterFrame.DISTANCE_UNSCALED).withEditReach(false)
                .withClipFloor(false);
        DgpRun run = dgp(settings, scaledRoot(1.25)).run(m, onto(m, target), i -> { });
        assertTrue(largestDeviation(m, run.output(), 1.25, true) > 1e-3 * m.skeleton().height());
    }

    @Test
    void shorterShouldersLowerTheResidualBelowTransfersAndStaySmooth() {
        Motion m = motion("cmu/05_20.bvh").frames(0, 300);
        Skeleton s = m.skeleton();
        double[] o = s.offsets();
        for (String name : List.of("LeftArm", "RightArm")) {
            int v = s.indexOf(name);
            for (int a = 0; a < 3; a++) {
                o[3 * v + a] *= 0.7;
            }
        }
        Skeleton target = s.withOffsets(o);
        for (DgpSettings settings : List.of(DgpSettings.defaults(), DgpSettings.defaults().withSteps(3),
                DgpSettings.defaults().withWarmStart(WarmStart.PLAIN).withCarrySpectralStep(false))) {
            DgpRun run = dgp(settings, COPY).run(m, onto(m, target), i -> { });
            RunSummary r = run.summary();
            assertTrue(r.residual() < 0.75 * r.transferResidual(), r.toString());
            assertTrue(r.maxBoneLengthError() < 1e-9 * s.height(), r.toString());
            assertEquals(300, r.frames());
            assertEquals(settings.steps(), r.stages());
            for (int t = 0; t < 300; t++) {
                assertTrue(run.frames().evaluations(t) >= settings.steps());
            }
        }
    }

    @Test
    void intermediateSkeletonsInterpolateBoneLengths() {
        Skeleton s = motion("cmu/05_20.bvh").skeleton();
        Skeleton t = scaled(s, 0.5);
        Skeleton mid = DistanceRetargeting.intermediate(s, t, 2, 5);
        for (int v = 1; v < s.vertexCount(); v++) {
            assertEquals(0.8 * s.boneLength(v), mid.boneLength(v), 1e-12);
        }
        assertTrue(DistanceRetargeting.intermediate(s, t, 5, 5) == t);
        assertTrue(DistanceRetargeting.intermediate(s, t, 0, 5) == s);
    }

    @Test
    void wrapMovesAnglesIntoOneTurn() {
        assertEquals(0.5, Angles.wrap(0.5));
        assertEquals(-Math.PI + 0.25, Angles.wrap(Math.PI + 0.25), 1e-15);
        assertEquals(Math.PI, Angles.wrap(-Math.PI), 1e-15);
        assertEquals(0.1, Angles.wrap(0.1 + 6 * Math.PI), 1e-12);
    }

    @Test
    void handlesSkeletonsWithOnlyRotationsOnTheRoot() {
        Skeleton.Builder b = Skeleton.builder();
        int root = b.addJoint("Root", -1, 0, 0, 0, List.of(Channel.Y_ROTATION, Channel.X_ROTATION));
        int arm = b.addJoint("Arm", root, 1, 0, 0, List.of(Channel.Z_ROTATION));
        b.addEndSite(arm, 1, 0, 0);
        Skeleton s = b.build();
        double[] values = new double[30];
        for (int t = 0; t < 10; t++) {
            values[3 * t] = 0.1 * t;
            values[3 * t + 1] = 0.05 * t;
            values[3 * t + 2] = Math.sin(t);
        }
        Motion m = Motion.ofOwned(s, 0.1, 10, values);
        DgpRun run = dgp(DgpSettings.defaults(), COPY).run(m, onto(m, scaled(s, 2)), i -> { });
        assertTrue(largestDeviation(m, run.output(), 2, false) < 1e-9);
    }

    /**
     * The paper's experiments on the demo clip (in the repository), default settings: clavicles 0.7,
     * 1.3, and 0.5 in 5 steps keep the mean acceleration within 1.25× the source's (issue 3's bound),
     * the hand and head contacts within a quarter of the transfer's error and the residual below
     * 0.65 × the transfer's; without the contact pairs (the paper's τ̂/τ · d at the contacts, which the
     * residual measures against) below half of it. The paper's weight 1 without smoothing jitters
     * (about 3× on 0.7).
     */
    @Test
    void defaultsKeepTheDemoClipSmoothAndItsContacts() {
        Motion m = BvhReader.read(Path.of("testdata/demo_contact.bvh")).motion();
        for (double[] c : new double[][] {{0.7, 1}, {1.3, 1}, {0.5, 5}}) {
            Skeleton target = m.skeleton().withOffsets(PlantedFeetTest.shoulders(m.skeleton(), c[0]));
            DgpRun run = dgp(DgpSettings.defaults().withSteps((int) c[1]), COPY).run(m, onto(m, target), i -> { });
            RunSummary s = run.summary();
            String label = "clavicles " + c[0] + " in " + (int) c[1] + " steps: " + s;
            assertTrue(s.accelerationRatio() <= 1.25, label);
            assertTrue(s.residual() < 0.65 * s.transferResidual(), label);
            RunSummary withoutPairs = dgp(DgpSettings.defaults().withSteps((int) c[1]).withContactWeight(0), COPY)
                    .run(m, onto(m, target), i -> { }).summary();
            assertTrue(withoutPairs.residual() < 0.5 * withoutPairs.transferResidual(), label + "; " + withoutPairs);
            List<ContactKept> contacts = RunReport.contacts(m, run, ContactOptions.defaults());
            assertTrue(contacts.size() > 10, label);
            assertTrue(RunReport.meanContactError(contacts, false) < 0.25 * RunReport.meanContactError(contacts, true),
                    label);
        }
        Skeleton target = m.skeleton().withOffsets(PlantedFeetTest.shoulders(m.skeleton(), 0.7));
        // (without the contact pairs, whose weight also damps the hands)
        RunSummary paper = dgp(DgpSettings.defaults().withAnchorWeight(1).withSmoothingFrames(0)
                .withFootWeight(1).withContactWeight(0), COPY).run(m, onto(m, target), i -> { }).summary();
        assertTrue(paper.accelerationRatio() > 2, paper.toString());
        RunSummary balanced = dgp(DgpSettings.defaults().withAnchorWeight(AnchorWeight.balanced(1)), COPY)
                .run(m.frames(0, 50), onto(m, target), i -> { }).summary();
        assertEquals(50, balanced.frames());
        assertEquals(DynDgp.of(m.skeleton(), target, 1, InterFrame.POSITION).balancedAnchorWeight(),
                balanced.anchorWeight(), 1e-12);
    }

    /**
     * --steps 5, guided (the default) against the paper's chain on 05_20 at clavicles × 0.5: at most
     * 2.5× the evaluations of one stage where the chain costs about 5×, and a residual within 5 % of
     * the chain's (measured: 15.5 and 48.3 evaluations per frame against 9.4 for one stage, residual
     * 0.02850 against 0.02755; docs/dgp.md, "Solver cost").
     */
    @Test
    void guidedStepsCostLittleMoreThanOneStageAndKeepTheChainsResidual() {
        Motion m = motion("cmu/05_20.bvh");
        Skeleton target = m.skeleton().withOffsets(PlantedFeetTest.shoulders(m.skeleton(), 0.5));
        DgpSettings d = DgpSettings.defaults();
        RunSummary one = dgp(d, COPY).run(m, onto(m, target), i -> { }).summary();
        RunSummary guided = dgp(d.withSteps(5), COPY).run(m, onto(m, target), i -> { }).summary();
        RunSummary chained = dgp(d.withSteps(5).withStageChain(StageChain.CHAINED), COPY).run(m, onto(m, target), i -> { }).summary();
        String label = "one " + one + "\nguided " + guided + "\nchained " + chained;
        assertTrue(guided.evaluations() <= 2.5 * one.evaluations(), label);
        assertTrue(chained.evaluations() >= 4 * one.evaluations(), label);
        assertTrue(guided.residual() <= 1.05 * chained.residual(), label);
        assertTrue(guided.accelerationRatio() <= 1.25, label);
    }

    /** A held pose (the same channel values on consecutive frames) stays held, without a solve. */
    @Test
    void repeatedSourceFramesRepeatTheOutputUnsolved() {
        Motion m = motion("cmu/05_20.bvh").frames(0, 120);
        int c = m.skeleton().channelCount();
        double[] v = m.values();
        for (int t = 41; t < 80; t++) {
            System.arraycopy(v, 40 * c, v, t * c, c);
        }
        Motion held = Motion.ofOwned(m.skeleton(), m.frameTimeSeconds(), 120, v);
        Skeleton target = m.skeleton().withOffsets(PlantedFeetTest.shoulders(m.skeleton(), 0.7));
        for (DgpSettings settings : List.of(DgpSettings.defaults().withSmoothingFrames(0), DgpSettings.defaults())) {
            DgpRun run = dgp(settings, COPY).run(held, onto(held, target), i -> { });
            for (int t = 41; t < 80; t++) {
                assertEquals(0, run.frames().evaluations(t), "frame " + t);
                assertTrue(run.frames().repeated(t) && run.frames().stopReason(t).isEmpty());
            }
            assertTrue(run.frames().evaluations(40) > 0 && run.frames().evaluations(80) > 0);
            // unsmoothed: the output repeats exactly; smoothed: away from the held span's ends too
            int margin = settings.smoothingFrames() == 0 ? 0 : 4;
            for (int t = 41 + margin; t < 80 - margin; t++) {
                assertArrayEquals(run.output().frame(40 + margin), run.output().frame(t), "frame " + t);
            }
        }
        // a clip that does not move at all gives one that does not move at all
        double[] still = new double[50 * c];
        for (int t = 0; t < 50; t++) {
            System.arraycopy(v, 0, still, t * c, c);
        }
        Motion statue = Motion.ofOwned(m.skeleton(), m.frameTimeSeconds(), 50, still);
        DgpRun run = dgp(DgpSettings.defaults(), COPY).run(statue, onto(statue, target), i -> { });
        for (int t = 1; t < 50; t++) {
            assertArrayEquals(run.output().frame(0), run.output().frame(t), "frame " + t);
        }
        assertTrue(run.frames().evaluations(0) > 0);
    }

    private static Motion motion(String relative) {
        Path p = SharedBvhData.file(relative);
        return BvhReader.read(p).motion();
    }
}
