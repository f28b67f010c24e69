package org.retarget.bench;

import java.util.List;
import java.util.Locale;
import org.retarget.analysis.ContactOptions;
import org.retarget.pipeline.DgpSettings;
import org.retarget.pipeline.RootTranslation;

/**
 * The paper's experiments (Section IV-A) with the default settings: {@code scripts/experiments}
 * (= {@code scripts/bench Experiments}). On the demo clip {@code testdata/demo_contact.bvh},
 * {@code cmu/13_26_gzcommon.bvh} and {@code cmu/05_20.bvh}: clavicles × 0.7, × 1.3, and × 0.5 in one
 * stage and with {@code --steps 5}. Per case: the relative residual of dgp and of angle transfer,
 * the source's contacts (pairs ≥ 4 bones apart within {@link #threshold}) and how far the pair distance
 * moves from the source's — mean over contacts of |span-mean distance − source's|, in file units
 * and in % of height — for dgp and for transfer, the mean acceleration over the source's, and the
 * evaluations per frame.
 */
public final class ExperimentsBenchmark {

    private ExperimentsBenchmark() {
    }

    /**
     * The contact threshold: 0.05 × height on the demo clip; 0.1 × height on the CMU clips, where no
     * pair comes within 0.05 (joint centres sit inside the flesh: a hand to the head in 13_26 at
     * 0.098 × height).
     */
    static double threshold(DgpCases.Clip clip) {
        return clip.label().startsWith("demo") ? 0.05 : 0.1;
    }

    public static void main(String[] args) {
        List<DgpCases.Clip> clips = DgpCases.clips("testdata/demo_contact.bvh", "cmu/13_26_gzcommon.bvh",
                "cmu/05_20.bvh");
        List<String> variants = args.length == 0 ? List.of("default") : List.of(args);
        for (String variant : variants) {
            DgpSettings d = JitterBenchmark.variant(variant);
            System.out.println("variant " + variant);
            run(clips, d);
        }
    }

    private static void run(List<DgpCases.Clip> clips, DgpSettings d) {
        System.out.printf(Locale.ROOT, "%-24s %-16s %8s %8s %5s %16s %16s %6s %6s %7s%n", "clip", "case", "residual",
                "transfer", "cont.", "dgp |d-d0|", "transfer |d-d0|", "acc", "accTr", "eval/f");
        for (DgpCases.Clip clip : clips) {
            System.out.printf(Locale.ROOT, "%s: %d frames, height %.2f, contacts within %.2f x height%n", clip.label(),
                    clip.motion().frameCount(), clip.motion().skeleton().height(), threshold(clip));
            for (Object[] c : List.of(new Object[] {"shoulders 0.7", 0.7, 1}, new Object[] {"shoulders 1.3", 1.3, 1},
                    new Object[] {"shoulders 0.5", 0.5, 1}, new Object[] {"shoulders 0.5 x5", 0.5, 5})) {
                double factor = (Double) c[1];
                int steps = (Integer) c[2];
                DgpCases.Figures f = DgpCases.run(clip.motion(), DgpCases.shoulders(clip.motion(), factor),
                        d.withSteps(steps), RootTranslation.COPY,
                        ContactOptions.defaults().withThresholdFraction(threshold(clip)));
                var s = f.summary();
                System.out.printf(Locale.ROOT, "%-24s %-16s %8.5f %8.5f %5d %7.3f (%5.2f%%) %7.3f (%5.2f%%) %6.3f %6.3f %7.1f%n",
                        clip.label(), (String) c[0], s.residual(), s.transferResidual(), f.contacts(),
                        f.contactErrorDgp(), 100 * f.contactErrorDgp() / f.height(), f.contactErrorTransfer(),
                        100 * f.contactErrorTransfer() / f.height(), s.accelerationRatio(),
                        s.transferAccelerationRatio(), s.meanEvaluations());
            }
        }
    }
}
