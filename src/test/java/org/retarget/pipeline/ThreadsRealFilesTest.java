package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.Executor;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.RejectedExecutionException;
import java.util.concurrent.Executors;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.SharedBvhData;
import org.retarget.dgp.DynDgp;
import org.retarget.skeleton.Correspondence;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.MorphologySpec;
import org.retarget.skeleton.Motion;

/**
 * A run's output does not depend on the threads it may use ({@link DistanceRetargeting#withThreads}):
 * the output smoothed and floored behind the solve on a helper thread ({@link StageOutput}) equals,
 * bit for bit, the same run on one thread, on real files of one tree and across rigs (where the
 * smoothing does not cross cuts); the figures the floor measures on the way are those of a pass
 * over the output.
 */
class ThreadsRealFilesTest {
    private static void sameOnOneAndTwoThreads(Motion clip, Morphology morphology, DgpSettings settings,
            AngleTransfer transfer) {
        DistanceRetargeting dgp = DistanceRetargeting.of(settings, transfer);
        DgpRun one = dgp.withThreads(1).run(clip, morphology, i -> { });
        DgpRun two = dgp.withThreads(2).run(clip, morphology, i -> { });
        assertEquals(1, dgp.withThreads(1).threads());
        assertEquals(2, dgp.withThreads(2).threads());
        assertArrayEquals(one.output().values(), two.output().values());
        assertEquals(one.summary().residual(), two.summary().residual());
        assertEquals(one.summary().evaluations(), two.summary().evaluations());
    }

    @Test
    void aLongCmuClipIsTheSameOnOneAndTwoThreads() {
        // 1,500 frames: 23 blocks handed to the helper and a part block, the positions the floor
        // takes kept for 1,024 frames (the solve waits for the helper before overwriting them)
        Motion clip = SharedBvhData.motion("cmu/13_26_gzcommon.bvh").frames(0, 1500);
        Morphology shorter = Morphology.identity(clip.skeleton()).scaled(List.of(MorphologySpec.parse("shoulders=0.7")));
        sameOnOneAndTwoThreads(clip, shorter, DgpSettings.defaults(), AngleTransfer.of(RootTranslation.COPY, 1));
        sameOnOneAndTwoThreads(clip, shorter, DgpSettings.defaults().withSteps(2),
                AngleTransfer.of(RootTranslation.COPY, 1));
    }

    /**
     * A trunk edit (world-held arms and head, their angles derived again behind the solve) and the
     * contact pairs (active on the demo's touching hands: the output differs without them) give
     * the same output on one and two threads.
     */
    @Test
    void worldHeldLimbsAndContactPairsAreTheSameOnOneAndTwoThreads() {
        Motion clip = SharedBvhData.motion("cmu/05_20.bvh").frames(0, 400);
        Morphology longerSpine = Morphology.identity(clip.skeleton()).scaled(List.of(MorphologySpec.parse("spine=1.2")));
        sameOnOneAndTwoThreads(clip, longerSpine, DgpSettings.defaults(), AngleTransfer.of(RootTranslation.COPY, 1));
        Motion demo = BvhReader.read(Path.of("testdata/demo_contact.bvh")).motion();
        Morphology longer = Morphology.identity(demo.skeleton()).scaled(List.of(MorphologySpec.parse("arms=1.2")));
        sameOnOneAndTwoThreads(demo, longer, DgpSettings.defaults(), AngleTransfer.of(RootTranslation.COPY, 1));
        DistanceRetargeting with = DistanceRetargeting.of(DgpSettings.defaults(), AngleTransfer.of(RootTranslation.COPY, 1));
        DistanceRetargeting without = DistanceRetargeting.of(DgpSettings.defaults().withContactWeight(0),
                AngleTransfer.of(RootTranslation.COPY, 1));
        assertFalse(Arrays.equals(with.run(demo, longer, i -> { }).output().values(),
                without.run(demo, longer, i -> { }).output().values()), "the contact pairs are active on the demo");
    }

    /**
     * A floored clip (the clip floor's re-solved touching rows, improved targets and protected runs,
     * after the helper's smoothing): alpttex19 at shoulders 0.7, whose solve is above the transfer's
     * residual, gives the same output on one and two threads.
     */
    @Test
    void aFlooredClipIsTheSameOnOneAndTwoThreads() {
        Motion clip = SharedBvhData.motion("other/misc/alpttex19_result_virtual_joints.bvh");
        Morphology shorter = Morphology.identity(clip.skeleton()).scaled(List.of(MorphologySpec.parse("shoulders=0.7")));
        AngleTransfer transfer = AngleTransfer.of(RootTranslation.COPY, 1);
        sameOnOneAndTwoThreads(clip, shorter, DgpSettings.defaults(), transfer);
        DgpRun floored = DistanceRetargeting.of(DgpSettings.defaults(), transfer).withThreads(2).run(clip, shorter, i -> { });
        DgpRun unfloored = DistanceRetargeting.of(DgpSettings.defaults().withClipFloor(false), transfer).withThreads(2)
                .run(clip, shorter, i -> { });
        assertFalse(Arrays.equals(floored.output().values(), unfloored.output().values()), "the clip is floored");
    }

    @Test
    void aHelperFarBehindTheSolveGivesTheSameOutput() throws InterruptedException {
        // every block handed to the helper starts 30 ms late: the solve runs ahead until it must wait
        // before overwriting the positions kept for 1,024 frames, the previous frame's included
        Motion clip = SharedBvhData.motion("cmu/13_26_gzcommon.bvh").frames(0, 1400);
        Morphology shorter = Morphology.identity(clip.skeleton()).scaled(List.of(MorphologySpec.parse("shoulders=0.7")));
        DistanceRetargeting dgp = DistanceRetargeting.of(DgpSettings.defaults(), AngleTransfer.of(RootTranslation.COPY, 1));
        DgpRun one = dgp.withThreads(1).run(clip, shorter, i -> { });
        ExecutorService thread = Executors.newSingleThreadExecutor();
        try {
            Executor late = task -> thread.execute(() -> {
                try {
                    Thread.sleep(30);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
                task.run();
            });
            DgpRun lagging = dgp.run(clip, Correspondence.identity(clip.skeleton()).withTarget(shorter.target()),
                    i -> { }, late);
            assertArrayEquals(one.output().values(), lagging.output().values());
            assertEquals(one.summary().residual(), lagging.summary().residual());
        } finally {
            thread.shutdownNow();
            thread.awaitTermination(10, TimeUnit.SECONDS);
        }
    }

    @Test
    void whatTheHelperFailsWithReachesTheCaller() {
        Motion clip = SharedBvhData.motion("cmu/05_20.bvh").frames(0, 200);
        Morphology shorter = Morphology.identity(clip.skeleton()).scaled(List.of(MorphologySpec.parse("shoulders=0.7")));
        DistanceRetargeting dgp = DistanceRetargeting.of(DgpSettings.defaults(), AngleTransfer.of(RootTranslation.COPY, 1));
        Executor refusing = task -> {
            throw new RejectedExecutionException("no helper today");
        };
        RejectedExecutionException e = assertThrows(RejectedExecutionException.class, () -> dgp.run(clip,
                Correspondence.identity(clip.skeleton()).withTarget(shorter.target()), i -> { }, refusing));
        assertEquals("no helper today", e.getMessage());
    }

    @Test
    void aRunAcrossRigsIsTheSameOnOneAndTwoThreads() {
        Motion clip = SharedBvhData.motion("cmu/05_20.bvh").frames(0, 300);
        Path rig = SharedBvhData.file("other/lafan1/bvhio_file1_lafan1.bvh");
        Correspondence map = Correspondence.automatic(clip.skeleton(), BvhReader.readSkeleton(rig));
        sameOnOneAndTwoThreads(clip, Morphology.onto(map), DgpSettings.defaults(),
                AngleTransfer.of(RootTranslation.COPY, 1).acrossRigs(RootTranslation.SCALE, 1));
    }

    @Test
    void theSmoothingChangesTheOutputItHandsBack() {
        // the helper's rows are the ones returned: without smoothing the same run differs
        Motion clip = SharedBvhData.motion("cmu/05_20.bvh").frames(0, 200);
        Morphology shorter = Morphology.identity(clip.skeleton()).scaled(List.of(MorphologySpec.parse("shoulders=0.7")));
        AngleTransfer transfer = AngleTransfer.of(RootTranslation.COPY, 1);
        double[] smoothed = DistanceRetargeting.of(DgpSettings.defaults(), transfer).withThreads(2)
                .run(clip, shorter, i -> { }).output().values();
        double[] raw = DistanceRetargeting.of(DgpSettings.defaults().withSmoothingFrames(0), transfer).withThreads(2)
                .run(clip, shorter, i -> { }).output().values();
        assertFalse(Arrays.equals(smoothed, raw));
    }

    @Test
    void theFiguresMeasuredAsTheOutputIsFlooredAreThoseOfAPassOverIt() {
        // one stage and a guided last stage feed RunFigures from TransferFloor: the same figures,
        // bit for bit, as RunFigures' own pass over the output (which computes its own positions;
        // 1,300 frames: beyond the 1,024 frames of positions StageOutput keeps)
        Motion clip = SharedBvhData.motion("cmu/13_26_gzcommon.bvh").frames(0, 1300);
        Morphology shorter = Morphology.identity(clip.skeleton()).scaled(List.of(MorphologySpec.parse("shoulders=0.7")));
        for (DgpSettings settings : List.of(DgpSettings.defaults(), DgpSettings.defaults().withSteps(2))) {
            DgpRun run = DistanceRetargeting.of(settings, AngleTransfer.of(RootTranslation.COPY, 1))
                    .run(clip, shorter, i -> { });
            DynDgp dgp = DynDgp.of(clip.skeleton(), shorter.target(), settings.delta(clip.skeleton().height()),
                    settings.interFrame());
            FrameLog log = new FrameLog(clip.frameCount());
            RunFigures pass = RunFigures.measure(clip, run.output(), run.transfer(), dgp, run.map(), null, log);
            RunSummary s = run.summary();
            assertEquals(pass.residual(), s.residual());
            assertEquals(pass.transferResidual(), s.transferResidual());
            assertEquals(pass.maxBoneLengthError(), s.maxBoneLengthError());
            assertEquals(pass.sourceAcceleration(), s.sourceAcceleration());
            assertEquals(pass.accelerationRatio(), s.accelerationRatio());
            assertEquals(pass.transferAccelerationRatio(), s.transferAccelerationRatio());
            for (int t = 0; t < clip.frameCount(); t++) {
                assertEquals(log.residual(t), run.frames().residual(t), "frame " + t);
                assertEquals(log.transferResidual(t), run.frames().transferResidual(t), "frame " + t);
            }
        }
    }

    @Test
    void threadsAreAtLeastOne() {
        DistanceRetargeting dgp = DistanceRetargeting.of(DgpSettings.defaults(), AngleTransfer.of(RootTranslation.COPY, 1));
        assertThrows(IllegalArgumentException.class, () -> dgp.withThreads(0));
    }
}
