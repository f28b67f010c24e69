package org.retarget.bench;

import java.util.List;
import org.retarget.dgp.InterFrame;
import org.retarget.pipeline.DgpSettings;
import org.retarget.pipeline.RootTranslation;
import org.retarget.pipeline.WarmStart;
import org.retarget.skeleton.Morphology;
import org.retarget.solve.NonMonotoneRule;
import org.retarget.solve.SpgOptions;

/**
 * The quality-versus-speed curve behind the dgp defaults: {@code scripts/bench ToleranceCurve}.
 * On cmu/01_03, cmu/05_20 and cmu/13_26 (clavicles × 0.7) and the demo clip if present, for
 * step-decrease tolerances 3e-3 … 3e-5 (the other settings at their defaults), the former stop rule
 * (relative decrease 1e-2 over M = 10 iterations) with and without the solver's other additions, then
 * the paper's literal choices one at a time at the default tolerance (and our additions switched off:
 * preconditioning, the extrapolated start, planted feet, the smoothing, the inter-frame weight back to
 * the paper's 1): residual
 * (dgp, transfer), acceleration ratio (output and transfer over source), evaluations and iterations per frame, contacts (count,
 * mean |distance − source| in % of height for dgp and transfer), frames/s of thread CPU time.
 * Figures are machine-independent except frames/s.
 */
public final class ToleranceCurveBenchmark {

    private ToleranceCurveBenchmark() {
    }

    public static void main(String[] args) {
        List<DgpCases.Clip> clips = DgpCases.clips("testdata/demo_contact.bvh", "cmu/01_03.bvh", "cmu/05_20.bvh",
                "cmu/13_26_gzcommon.bvh");
        double[] tolerances = {3e-3, 1e-3, 3e-4, 1e-4, 3e-5};
        DgpSettings d = DgpSettings.defaults();
        System.out.println(DgpCases.Figures.header());
        for (DgpCases.Clip clip : clips) {
            Morphology m = DgpCases.shoulders(clip.motion(), 0.7);
            // warm the JIT once per clip so the first row's frames/s is comparable
            DgpCases.run(clip.motion().frames(0, Math.min(300, clip.motion().frameCount())),
                    DgpCases.shoulders(clip.motion().frames(0, 1), 0.7), d, RootTranslation.COPY);
            for (double tol : tolerances) {
                DgpSettings s = d.withSpg(d.spg().withStepDecreaseTolerance(tol));
                System.out.println(DgpCases.run(clip.motion(), m, s, RootTranslation.COPY)
                        .row(clip.label(), "tol " + tol + (tol == d.spg().stepDecreaseTolerance() ? " (default)" : "")));
            }
            SpgOptions former = d.spg().withStepDecreaseTolerance(0).withRelativeDecreaseTolerance(1e-2);
            List<Object[]> variants = List.of(
                    new Object[] {"former stop (relative 1e-2 over 10)", d.withSpg(former)},
                    new Object[] {"former stop and solver", d.withSpg(former).withPrecondition(false)
                            .withWarmStart(WarmStart.PREDICTED)},
                    new Object[] {"no preconditioning", d.withPrecondition(false)},
                    new Object[] {"warm-start predicted", d.withWarmStart(WarmStart.PREDICTED)},
                    new Object[] {"inter-frame distance", d.withInterFrame(InterFrame.DISTANCE)},
                    new Object[] {"inter-frame distance-unscaled", d.withInterFrame(InterFrame.DISTANCE_UNSCALED)},
                    new Object[] {"warm-start plain", d.withWarmStart(WarmStart.PLAIN)},
                    new Object[] {"fresh spectral step", d.withCarrySpectralStep(false)},
                    new Object[] {"transfer check", d.withTransferCheck(true)},
                    new Object[] {"nonmonotone zh", d.withSpg(d.spg().withRule(NonMonotoneRule.ZHANG_HAGER))},
                    new Object[] {"no keep-feet", d.withFootWeight(0)},
                    new Object[] {"no smoothing", d.withSmoothingFrames(0)},
                    new Object[] {"anchor weight 1", d.withAnchorWeight(1).withFootWeight(1)},
                    new Object[] {"anchor 1, no smoothing", d.withAnchorWeight(1).withFootWeight(1)
                            .withSmoothingFrames(0)},
                    new Object[] {"anchor 1, no smoothing, tol 3e-5", d.withAnchorWeight(1).withFootWeight(1)
                            .withSmoothingFrames(0).withSpg(d.spg().withStepDecreaseTolerance(3e-5))},
                    new Object[] {"paper literal (--paper)", d.paperLiteral()});
            for (Object[] v : variants) {
                System.out.println(DgpCases.run(clip.motion(), m, (DgpSettings) v[1], RootTranslation.COPY)
                        .row(clip.label(), (String) v[0]));
            }
            System.out.flush();
        }
    }
}
