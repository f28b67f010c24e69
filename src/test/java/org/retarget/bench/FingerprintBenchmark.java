package org.retarget.bench;

import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.retarget.bvh.BvhReader;
import org.retarget.pipeline.AngleTransfer;
import org.retarget.pipeline.DgpRun;
import org.retarget.pipeline.DgpSettings;
import org.retarget.pipeline.DistanceRetargeting;
import org.retarget.pipeline.RootTranslation;
import org.retarget.pipeline.RunSummary;
import org.retarget.pipeline.StageChain;
import org.retarget.pipeline.WarmStart;
import org.retarget.skeleton.Correspondence;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.MorphologySpec;
import org.retarget.skeleton.Motion;

/**
 * Bit-exact fingerprints of dgp runs, to show that a refactoring leaves results identical:
 * {@code scripts/bench Fingerprint > before.txt}, change the code, run again and {@code diff}. Per
 * case (one stage, the paper's settings, guided and chained steps, across rigs, each warm start,
 * the transfer check) it prints every figure of the {@link RunSummary} but the timings, with all
 * digits, and hashes of the output motion's values and of the per-frame log. Machine-independent:
 * no timing enters a line.
 */
public final class FingerprintBenchmark {
    private static final Path DATA = Path.of("../shared/data/bvh");

    private FingerprintBenchmark() {
    }

    public static void main(String[] args) throws Exception {
        int frames = args.length > 0 ? Integer.parseInt(args[0]) : 120;
        DgpSettings d = DgpSettings.defaults();
        List<Object[]> variants = List.of(new Object[] {"default", d}, new Object[] {"paper", d.paperLiteral()},
                new Object[] {"smooth0", d.withSmoothingFrames(0)},
                new Object[] {"steps3", d.withSteps(3)},
                new Object[] {"chained3", d.withSteps(3).withStageChain(StageChain.CHAINED)},
                new Object[] {"plain-check", d.withWarmStart(WarmStart.PLAIN).withTransferCheck(true)},
                new Object[] {"predicted-nopc", d.withWarmStart(WarmStart.PREDICTED).withPrecondition(false)});
        AngleTransfer transfer = AngleTransfer.of(RootTranslation.COPY, 1).acrossRigs(RootTranslation.SCALE, 1);
        for (String file : List.of("cmu/05_20.bvh", "cmu/13_26_gzcommon.bvh", "other/bvhio/bvhio_file2_jointRoot_6ch.bvh")) {
            Motion m = clip(file, frames);
            Morphology shorter = Morphology.identity(m.skeleton()).scaled(List.of(MorphologySpec.parse("all=1.1")));
            try {
                shorter = Morphology.identity(m.skeleton()).scaled(List.of(MorphologySpec.parse("shoulders=0.7")));
            } catch (RuntimeException e) {
                // no shoulders group on this rig: all=1.1
            }
            for (Object[] v : variants) {
                print(file, (String) v[0], DistanceRetargeting.of((DgpSettings) v[1], transfer).run(m, shorter, i -> { }));
            }
        }
        Motion clip = clip("cmu/05_20.bvh", frames);
        for (String rig : List.of("other/lafan1/bvhio_file1_lafan1.bvh", "other/mocopi/mcp_persor_jump.bvh")) {
            Correspondence map = Correspondence.automatic(clip.skeleton(), BvhReader.readSkeleton(DATA.resolve(rig)));
            for (Object[] v : variants) {
                print("05_20->" + rig, (String) v[0],
                        DistanceRetargeting.of((DgpSettings) v[1], transfer).run(clip, Morphology.onto(map), i -> { }));
            }
        }
    }

    private static Motion clip(String file, int frames) {
        Motion m = BvhReader.read(DATA.resolve(file)).motion();
        return m.frameCount() > frames ? m.frames(0, frames) : m;
    }

    private static void print(String file, String variant, DgpRun run) {
        RunSummary s = run.summary();
        Motion out = run.output();
        int outputHash = 1;
        for (int t = 0; t < out.frameCount(); t++) {
            outputHash = 31 * outputHash + Arrays.hashCode(out.frame(t));
        }
        int logHash = 1;
        for (int t = 0; t < run.frames().frameCount(); t++) {
            logHash = 31 * logHash + Double.hashCode(run.frames().stress(t));
            logHash = 31 * logHash + Double.hashCode(run.frames().residual(t));
            logHash = 31 * logHash + Double.hashCode(run.frames().transferResidual(t));
            logHash = 31 * logHash + run.frames().iterations(t);
            logHash = 31 * logHash + run.frames().evaluations(t);
            logHash = 31 * logHash + run.frames().stopReason(t).map(Enum::name).orElse("null").hashCode();
        }
        System.out.printf(Locale.ROOT, "%s %s frames %d stages %d pairs %d anchors %d aw %.17g delta %.17g it %d ev %d"
                        + " maxIt %d maxEv %d res %.17g tr %.17g bone %.17g srcAcc %.17g acc %.17g tacc %.17g out %08x log %08x%n",
                file, variant, s.frames(), s.stages(), s.pairs(), s.anchors(), s.anchorWeight(), s.delta(), s.iterations(),
                s.evaluations(), s.maxIterations(), s.maxEvaluations(), s.residual(), s.transferResidual(),
                s.maxBoneLengthError(), s.sourceAcceleration(), s.accelerationRatio(), s.transferAccelerationRatio(),
                outputHash, logHash);
    }
}
