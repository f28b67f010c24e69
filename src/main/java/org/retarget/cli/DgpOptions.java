package org.retarget.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Locale;
import org.retarget.analysis.ContactOptions;
import org.retarget.dgp.InterFrame;
import org.retarget.pipeline.AnchorWeight;
import org.retarget.pipeline.AngleTransfer;
import org.retarget.pipeline.DgpRetargeter;
import org.retarget.pipeline.DgpSettings;
import org.retarget.pipeline.DistanceRetargeting;
import org.retarget.pipeline.Progress;
import org.retarget.pipeline.Retargeter;
import org.retarget.pipeline.RootTranslation;
import org.retarget.pipeline.StageChain;
import org.retarget.pipeline.WarmStart;
import org.retarget.solve.NonMonotoneRule;
import org.retarget.solve.SpgOptions;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * The options that only {@code --method dgp} uses (the distance-based method: solver, stop rule,
 * warm start, intermediate skeletons, run report), mixed into {@link RetargetCommand} with
 * {@code @Mixin}. Defaults are the measured best (see the README and issue 3's closing note); the
 * paper's literal choices stay available ({@code --inter-frame distance-unscaled},
 * {@code --warm-start plain}, {@code --nonmonotone zh}, {@code --fresh-spectral-step}).
 */
@Command
public final class DgpOptions {
    @Option(names = "--paper",
            description = "dgp: the paper's literal method, to compare with: the unscaled inter-frame distance, plain warm start, SPG2's initial step on every frame, inter-frame weight 1, no planted feet, no smoothing, no transfer check, no preconditioning, chained steps. Overrides those options; --steps, --delta, the stop rule and the limits still apply. e.g. --paper")
    boolean paper;

    @Option(names = "--steps", paramLabel = "K", defaultValue = "1",
            description = "dgp: reach the target in K stages of linearly interpolated bone lengths (the paper: 5 steps for -50%%); the first K-1 retarget each other's output as a path, the last fits the source's own distances from it (--chained-steps: the paper's chain). Default: ${DEFAULT-VALUE}. e.g. --steps 5")
    int steps;

    @Option(names = "--delta", paramLabel = "UNITS",
            description = "dgp: interaction threshold: pairs whose interaction distance (closest approach if the motion continues) is below it get priority 1. Default: 0.1 x the skeleton height, in file units. e.g. --delta 2.5")
    Double delta;

    @Option(names = "--interaction-horizon", paramLabel = "FRAMES",
            description = "dgp: the interaction distance looks at most FRAMES ahead (default: unbounded, the closest approach however far ahead). e.g. --interaction-horizon 30")
    Double interactionHorizon;

    @Option(names = "--inter-frame", paramLabel = "FORM", defaultValue = "position",
            converter = InterFrameConverter.class,
            description = "dgp: inter-frame terms: position (distance 0 to the previous solved position moved by the scaled source displacement; default), distance (the paper's inter-frame distance, scaled to the target body), distance-unscaled (the paper's literal, unscaled reading). e.g. --inter-frame distance")
    InterFrame interFrame;

    @Option(names = "--warm-start", paramLabel = "MODE", defaultValue = "extrapolated",
            converter = WarmStartConverter.class,
            description = "dgp: start of frame t: extrapolated (previous solution plus the source's change of angles plus half the last change of dgp's correction; default), predicted (without that half) or plain (the previous solution, as in the paper). e.g. --warm-start plain")
    WarmStart warmStart;

    @Option(names = "--nonmonotone", paramLabel = "RULE", defaultValue = "gll",
            converter = RuleConverter.class,
            description = "dgp: non-monotone line search of SPG: gll (Grippo-Lampariello-Lucidi, M = --memory; default) or zh (Zhang-Hager, eta 0.99, as in MDjeep). e.g. --nonmonotone zh")
    NonMonotoneRule rule;

    @Option(names = "--memory", paramLabel = "M", defaultValue = "10",
            description = "dgp: SPG memory M, the window of the GLL line search. Default: ${DEFAULT-VALUE}. e.g. --memory 5")
    int memory;

    @Option(names = "--tolerance", paramLabel = "REL",
            description = "dgp: stop a frame when the next step would lower the stress by less than this fraction of it (first-order; 0: off). Default: " + DgpSettings.DEFAULT_STEP_TOLERANCE + ". e.g. --tolerance 1e-4")
    Double tolerance;

    @Option(names = "--gradient-tolerance", paramLabel = "EPS",
            description = "dgp: also stop when the projected gradient's largest component is <= EPS. Default: " + DgpSettings.DEFAULT_GRADIENT_TOLERANCE + ". e.g. --gradient-tolerance 1e-8")
    Double gradientTolerance;

    @Option(names = "--max-iterations", paramLabel = "N",
            description = "dgp: SPG iterations per frame and stage at most. Default: " + DgpSettings.DEFAULT_MAX_ITERATIONS + ". e.g. --max-iterations 50")
    Integer maxIterations;

    @Option(names = "--max-evaluations", paramLabel = "N",
            description = "dgp: stress evaluations per frame and stage at most. Default: " + DgpSettings.DEFAULT_MAX_EVALUATIONS + ". e.g. --max-evaluations 100")
    Integer maxEvaluations;

    @Option(names = "--precondition", negatable = true, defaultValue = "true", fallbackValue = "true",
            description = "dgp: scale the solver's step per angle by the joint's kinematic weight (not in the paper). On by default; with --tolerance below 1e-4 use --no-precondition (it lets the arms wander along flat valleys: 1.5x the source's acceleration on cmu/13_26 at 3e-5).")
    boolean precondition;

    @Option(names = "--chained-steps",
            description = "dgp: with --steps, build every stage from the previous stage's output and solve each to the full tolerance, as the paper (K times one stage's cost). Default: the last stage fits the source's distances, started from the path of the others.")
    boolean chainedSteps;

    @Option(names = "--fresh-spectral-step",
            description = "dgp: restart SPG's spectral step on every frame instead of carrying it over from the previous frame.")
    boolean freshSpectralStep;

    @Option(names = "--transfer-check", negatable = true, defaultValue = "false", fallbackValue = "true",
            description = "dgp: start a frame from the transfer angles when their stress is lower than the warm start's (escapes a basin that became worse than the baseline; 2 evaluations per frame; useful with --anchor-weight 1). Off by default, the paper's plain loop. e.g. --transfer-check")
    boolean transferCheck;

    @Option(names = "--anchor-weight", paramLabel = "W", defaultValue = "3.5x",
            description = "dgp: weight of the inter-frame terms that tie each frame to the previous one: a number > 0 (the paper: 1), or Nx for N times the balanced weight (the intra-frame pairs' total path priority over the number of inter-frame terms, 11.8 on CMU); 'balanced' is 1x. Larger: smoother output, higher residual; at 1 the output jitters (use --smooth 0 with it: smoothing light terms blends basins). Default: ${DEFAULT-VALUE} (41 on CMU). e.g. --anchor-weight 1 --smooth 0")
    String anchorWeight;

    @Option(names = "--smooth", paramLabel = "FRAMES",
            description = "dgp: sigma, in frames, of a Gaussian smoothing of what dgp changed relative to the angle transfer (joint rotations, per joint); the source's own motion is not smoothed; 0: off, the paper's output. Default: " + DgpSettings.DEFAULT_SMOOTHING_FRAMES + ". e.g. --smooth 0")
    Double smooth;

    @Option(names = "--keep-feet", negatable = true, defaultValue = "true", fallbackValue = "true",
            description = "dgp: hold feet that are planted in the source (ankle and toe vertices that barely move near their lowest height) where the angle transfer puts them; not in the paper. On by default; --no-keep-feet is the paper's instance.")
    boolean keepFeet;

    @Option(names = "--foot-weight", paramLabel = "W",
            description = "dgp: weight of the planted-feet terms of --keep-feet. Default: the weight of the inter-frame terms (--anchor-weight). e.g. --foot-weight 3")
    Double footWeight;

    @Option(names = "--contact-threshold", paramLabel = "FRACTION", defaultValue = "0.05",
            description = "dgp report: source vertices (>= 4 bones apart) closer than FRACTION x height are contacts. Default: ${DEFAULT-VALUE}. e.g. --contact-threshold 0.1")
    double contactThreshold;

    @Option(names = "--report", paramLabel = "FILE.json",
            description = "dgp: write a JSON run report: summary, contacts (source, transfer and dgp distances), and per frame stress, residual, iterations, evaluations, stop reason. e.g. --report run.json")
    Path report;

    /** The settings these options describe. */
    DgpSettings settings() {
        Arguments.atLeast("--steps", steps, 1);
        Arguments.atLeast("--memory", memory, 1);
        DgpSettings d = DgpSettings.defaults();
        SpgOptions spg = d.spg().withRule(rule).withMemory(memory);
        if (tolerance != null) {
            nonNegative("--tolerance", tolerance);
            spg = spg.withStepDecreaseTolerance(tolerance);
        }
        if (gradientTolerance != null) {
            nonNegative("--gradient-tolerance", gradientTolerance);
            spg = spg.withProjectedGradientTolerance(gradientTolerance);
        }
        if (maxIterations != null) {
            spg = spg.withMaxIterations(Arguments.atLeast("--max-iterations", maxIterations, 1));
        }
        if (maxEvaluations != null) {
            spg = spg.withMaxEvaluations(Arguments.atLeast("--max-evaluations", maxEvaluations, 1));
        }
        DgpSettings s = d.withSpg(spg).withSteps(steps).withInterFrame(interFrame).withWarmStart(warmStart)
                .withCarrySpectralStep(!freshSpectralStep).withTransferCheck(transferCheck)
                .withStageChain(chainedSteps ? StageChain.CHAINED : StageChain.GUIDED).withPrecondition(precondition);
        if (delta != null) {
            nonNegative("--delta", delta);
            s = s.withDeltaUnits(delta);
        }
        if (interactionHorizon != null) {
            s = s.withInteractionHorizon(Arguments.positive("--interaction-horizon", interactionHorizon));
        }
        s = s.withAnchorWeight(anchorWeight(anchorWeight));
        if (smooth != null) {
            nonNegative("--smooth", smooth);
            s = s.withSmoothingFrames(smooth);
        }
        double feet = DgpSettings.DEFAULT_FOOT_WEIGHT;
        if (footWeight != null) {
            nonNegative("--foot-weight", footWeight);
            feet = footWeight;
        }
        s = s.withFootWeight(keepFeet ? feet : 0);
        Arguments.positive("--contact-threshold", contactThreshold);
        return paper ? s.paperLiteral() : s;
    }

    /** The value of {@code --anchor-weight}: a number > 0, {@code Nx} (N × balanced) or {@code balanced}. */
    static AnchorWeight anchorWeight(String value) {
        String v = value.trim();
        if (v.equalsIgnoreCase("balanced")) {
            return AnchorWeight.balanced(1);
        }
        boolean relative = v.endsWith("x") || v.endsWith("X");
        double w;
        try {
            w = Double.parseDouble(relative ? v.substring(0, v.length() - 1) : v);
        } catch (NumberFormatException e) {
            w = Double.NaN;
        }
        if (!(w > 0) || Double.isInfinite(w)) {
            throw new UserError(ExitCode.USAGE, "--anchor-weight must be a number > 0, Nx (N times the balanced"
                    + " weight, e.g. 3.5x) or 'balanced', was '" + value + "'");
        }
        return relative ? AnchorWeight.balanced(w) : AnchorWeight.of(w);
    }

    private static void nonNegative(String option, double value) {
        if (!(value >= 0) || Double.isInfinite(value)) {
            throw new UserError(ExitCode.USAGE, option + " must be a number >= 0, was " + value);
        }
    }

    /**
     * The distance-based retargeter of {@code --method dgp} with these settings, showing
     * {@code progress}, printing its summary on {@code summary} (null: quiet) and writing
     * {@code --report}.
     */
    Retargeter retargeter(AngleTransfer transfer, Progress progress, PrintWriter summary) {
        DgpSettings settings = settings();
        return new DgpRetargeter(DistanceRetargeting.of(settings, transfer),
                ContactOptions.defaults().withThresholdFraction(contactThreshold), progress, summary, report);
    }

    /** Lower-case, hyphenated enum names. */
    static String cliName(Enum<?> e) {
        return e.name().toLowerCase(Locale.ROOT).replace('_', '-');
    }

    static <E extends Enum<E>> E parse(Class<E> type, String value, String expected) {
        for (E e : type.getEnumConstants()) {
            if (cliName(e).equalsIgnoreCase(value)) {
                return e;
            }
        }
        throw new CommandLine.TypeConversionException("expected " + expected + ", was '" + value + "'");
    }

    /** {@code position}, {@code distance}, {@code distance-unscaled}. */
    static final class InterFrameConverter implements CommandLine.ITypeConverter<InterFrame> {
        @Override
        public InterFrame convert(String value) {
            return parse(InterFrame.class, value, "position, distance or distance-unscaled");
        }
    }

    /** {@code plain}, {@code predicted}. */
    static final class WarmStartConverter implements CommandLine.ITypeConverter<WarmStart> {
        @Override
        public WarmStart convert(String value) {
            return parse(WarmStart.class, value, "extrapolated, predicted or plain");
        }
    }

    /** {@code gll}, {@code zh}. */
    static final class RuleConverter implements CommandLine.ITypeConverter<NonMonotoneRule> {
        @Override
        public NonMonotoneRule convert(String value) {
            if (value.equalsIgnoreCase("gll")) {
                return NonMonotoneRule.GLL;
            }
            if (value.equalsIgnoreCase("zh") || value.equalsIgnoreCase("zhang-hager")) {
                return NonMonotoneRule.ZHANG_HAGER;
            }
            throw new CommandLine.TypeConversionException("expected gll or zh, was '" + value + "'");
        }
    }
}
