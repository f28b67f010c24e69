package org.retarget.bench;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.retarget.bvh.BvhReader;
import org.retarget.pipeline.AngleTransfer;
import org.retarget.pipeline.DgpSettings;
import org.retarget.pipeline.DistanceRetargeting;
import org.retarget.pipeline.RootTranslation;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.MorphologySpec;
import org.retarget.skeleton.Motion;

/**
 * Robustness sweep: {@code scripts/bench DgpSweep} runs dgp with the default settings on the first 200
 * frames of every shared file outside {@code edge/} (clavicles × 0.7 where the {@code shoulders}
 * group resolves, else {@code all=1.1}) and prints per file the residual of dgp and transfer, the
 * acceleration ratio, evaluations per frame and the largest bone-length error, flagging CHECK when
 * the residual is not below transfer's, a bone is off by more than 1e-6 of height, or the
 * acceleration ratio is 1.5 or more; FAIL on an exception. An argument names other settings
 * ({@link JitterBenchmark#variant}, e.g. {@code scripts/bench DgpSweep nocheck}).
 */
public final class DgpSweepBenchmark {
    private DgpSweepBenchmark() {
    }

    public static void main(String[] args) throws Exception {
        List<Path> files;
        try (Stream<Path> s = Files.walk(Path.of("../shared/data/bvh"))) {
            files = s.filter(p -> p.toString().endsWith(".bvh") && !p.toString().contains("/edge/")).sorted().toList();
        }
        // an optional variant name of JitterBenchmark#variant, e.g. paper or nocheck
        DgpSettings settings = args.length == 0 ? DgpSettings.defaults() : JitterBenchmark.variant(args[0]);
        var dgp = DistanceRetargeting.of(settings, AngleTransfer.of(RootTranslation.COPY, 1));
        for (Path p : files) {
            try {
                Motion m = BvhReader.read(p).motion();
                if (m.frameCount() > 200) m = m.frames(0, 200);
                Morphology morph;
                try {
                    morph = Morphology.identity(m.skeleton()).scaled(List.of(MorphologySpec.parse("shoulders=0.7")));
                } catch (RuntimeException e) {
                    morph = Morphology.identity(m.skeleton()).scaled(List.of(MorphologySpec.parse("all=1.1")));
                }
                var r = dgp.run(m, morph, i -> { }).summary();
                boolean bad = !(r.residual() <= r.transferResidual() + 1e-12) || Double.isNaN(r.residual()) || r.maxBoneLengthError() > 1e-6 * m.skeleton().height() || !(r.accelerationRatio() < 1.5);
                System.out.printf("%s %s frames %d res %.5f tr %.5f acc %.3f evals %.1f bone %.1e%n", bad ? "CHECK" : "ok   ", p, r.frames(), r.residual(), r.transferResidual(), r.accelerationRatio(), r.meanEvaluations(), r.maxBoneLengthError());
            } catch (Exception e) {
                System.out.println("FAIL  " + p + " " + e);
            }
        }
    }
}
