package org.retarget.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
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
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * The options that only {@code --method dgp} uses (the distance-based method: solver, stop rule,
 * warm start, intermediate skeletons, run report), mixed into {@link RetargetCommand} with
 * {@code @Mixin}. The main help shows {@code --steps} and {@code --report}; the others are the
 * solver and research knobs of {@code retarget help dgp}, grouped by {@link #HELP_GROUPS}. Defaults
 * are the measured best (docs/dgp.md); {@code --paper} gives the paper's literal choices.
 */
@Command
public final class DgpOptions {
    /** The command this is mixed into (null when parsed on its own). */
    @Spec(Spec.Target.MIXEE)
    CommandSpec mixee;

    /** These options' own spec (when parsed on their own). */
    @Spec
    CommandSpec self;

    /** The headings of {@code retarget help dgp} and the options under each, in order. */
    static final Map<String, List<String>> HELP_GROUPS = helpGroups();

    private static Map<String, List<String>> helpGroups() {
        Map<String, List<String>> g = new LinkedHashMap<>();
        g.put("The paper's method", List.of("--paper", "--chained-steps"));
        g.put("Terms of the instance", List.of("--delta", "--interaction-horizon", "--inter-frame", "--anchor-weight",
                "--keep-feet", "--foot-weight", "--posture-weight", "--contact-weight", "--edit-reach", "--clip-floor", "--transfer-twist"));
        g.put("Start of each frame", List.of("--warm-start", "--transfer-check"));
        g.put("Solver and stop rule", List.of("--tolerance", "--gradient-tolerance", "--max-iterations",
                "--max-evaluations", "--nonmonotone", "--memory", "--precondition", "--fresh-spectral-step"));
        g.put("Output and report", List.of("--smooth", "--contact-threshold"));
        return g;
    }

    @Option(hidden = true, names = "--paper",
            description = "The paper's literal method: unscaled inter-frame distance, plain warm start, weight 1, chained steps, none of our terms or floors. Options given with it override.")
    boolean paper;

    @Option(names = "--steps", paramLabel = "K", defaultValue = "1",
            description = "dgp: K stages of bone lengths (the paper: 5). e.g. --steps 5")
    int steps;

    @Option(hidden = true, names = "--delta", paramLabel = "UNITS",
            description = "Pairs whose interaction distance is below it get priority 1. Default: 0.1 x height. e.g. --delta 2.5")
    Double delta;

    @Option(hidden = true, names = "--interaction-horizon", paramLabel = "SEC",
            description = "The interaction distance looks SEC seconds ahead (default 1; --paper: no end). e.g. --interaction-horizon 0.25")
    Double interactionHorizon;

    @Option(hidden = true, names = "--inter-frame", paramLabel = "FORM", defaultValue = "position",
            converter = InterFrameConverter.class,
            description = "position (default), distance (the paper's, scaled) or distance-unscaled. e.g. --inter-frame distance")
    InterFrame interFrame;

    @Option(hidden = true, names = "--warm-start", paramLabel = "MODE", defaultValue = "extrapolated",
            converter = WarmStartConverter.class,
            description = "Start of frame t: extrapolated (default), predicted or plain (the previous solution, the paper). e.g. --warm-start plain")
    WarmStart warmStart;

    @Option(hidden = true, names = "--nonmonotone", paramLabel = "RULE", defaultValue = "gll",
            converter = RuleConverter.class,
            description = "Line search: gll (default; window --memory) or zh (Zhang-Hager, eta 0.99, as in MDjeep). e.g. --nonmonotone zh")
    NonMonotoneRule rule;

    @Option(hidden = true, names = "--memory", paramLabel = "M", defaultValue = "10",
            description = "The gll line search's window. Default: ${DEFAULT-VALUE}. e.g. --memory 5")
    int memory;

    @Option(hidden = true, names = "--tolerance", paramLabel = "REL",
            description = "Stop a frame when the next step would gain less than this fraction of the stress (0: off). Default: " + DgpSettings.DEFAULT_STEP_TOLERANCE + ". e.g. --tolerance 1e-4")
    Double tolerance;

    @Option(hidden = true, names = "--gradient-tolerance", paramLabel = "EPS",
            description = "Also stop when the projected gradient's largest component is <= EPS. Default: " + DgpSettings.DEFAULT_GRADIENT_TOLERANCE + ". e.g. --gradient-tolerance 1e-8")
    Double gradientTolerance;

    @Option(hidden = true, names = "--max-iterations", paramLabel = "N",
            description = "SPG iterations per frame and stage at most. Default: " + DgpSettings.DEFAULT_MAX_ITERATIONS + ". e.g. --max-iterations 50")
    Integer maxIterations;

    @Option(hidden = true, names = "--max-evaluations", paramLabel = "N",
            description = "Stress evaluations per frame and stage at most. Default: " + DgpSettings.DEFAULT_MAX_EVALUATIONS + ". e.g. --max-evaluations 100")
    Integer maxEvaluations;

    @Option(hidden = true, names = "--precondition", negatable = true, defaultValue = "true", fallbackValue = "true",
            description = "Scale each angle's step by its kinematic weight (default; not in the paper). Off below --tolerance 1e-4.")
    boolean precondition;

    @Option(hidden = true, names = "--chained-steps", negatable = true,
            description = "With --steps: build each stage from the previous one's output and solve it fully, as the paper (K times one stage's cost).")
    boolean chainedSteps;

    @Option(hidden = true, names = "--fresh-spectral-step", negatable = true,
            description = "Restart SPG's step each frame (the paper; off by default).")
    boolean freshSpectralStep;

    @Option(hidden = true, names = "--transfer-check", negatable = true, defaultValue = "false", fallbackValue = "true",
            description = "Start a frame from the transfer angles when their stress is lower (2 evaluations; helps with --anchor-weight 1).")
    boolean transferCheck;

    @Option(hidden = true, names = "--anchor-weight", paramLabel = "W", defaultValue = "3.5x",
            description = "Weight of the inter-frame terms: a number (the paper: 1), Nx (N x balanced) or balanced. Default: ${DEFAULT-VALUE}. e.g. --anchor-weight 1")
    String anchorWeight;

    @Option(hidden = true, names = "--smooth", paramLabel = "FRAMES",
            description = "Sigma in frames of a Gaussian smoothing of what dgp changed over the transfer (0: off, the paper). Default: " + DgpSettings.DEFAULT_SMOOTHING_FRAMES + ". e.g. --smooth 0")
    Double smooth;

    @Option(hidden = true, names = "--keep-feet", negatable = true, defaultValue = "true", fallbackValue = "true",
            description = "Hold planted feet where the transfer puts them (on by default).")
    boolean keepFeet;

    @Option(hidden = true, names = "--foot-weight", paramLabel = "W",
            description = "Weight of the planted-feet terms (default: the inter-frame terms' weight). e.g. --foot-weight 3")
    Double footWeight;

    @Option(hidden = true, names = "--posture-weight", paramLabel = "N",
            description = "Weight N x balanced of the transfer's posture (x10 off the arms on reach; 0: off). Default: " + DgpSettings.DEFAULT_POSTURE_WEIGHT + ". e.g. --posture-weight 0")
    Double postureWeight;

    @Option(hidden = true, names = "--contact-weight", paramLabel = "K",
            description = "Weight K of the hands' contacts with each other and the head (0: off). Default: " + (int) DgpSettings.DEFAULT_CONTACT_WEIGHT + ". e.g. --contact-weight 0")
    Double contactWeight;

    @Option(hidden = true, names = "--edit-reach", negatable = true, defaultValue = "true", fallbackValue = "true",
            description = "Move only the joints the --scale edit reaches (default).")
    boolean editReach;

    @Option(hidden = true, names = "--clip-floor", negatable = true, defaultValue = "true", fallbackValue = "true",
            description = "One rig: move a clip above the transfer's error to it (default).")
    boolean clipFloor;

    @Option(hidden = true, names = "--transfer-twist", negatable = true, defaultValue = "true", fallbackValue = "true",
            description = "One rig: the turn no distance sees is the transfer's (default).")
    boolean transferTwist;

    @Option(hidden = true, names = "--contact-threshold", paramLabel = "FRACTION", defaultValue = "0.05",
            description = "Report: vertices >= 4 bones apart within FRACTION x height touch. Default: ${DEFAULT-VALUE}. e.g. --contact-threshold 0.1")
    double contactThreshold;

    @Option(names = "--report", paramLabel = "FILE.json",
            description = "dgp: write a JSON run report. e.g. --report run.json")
    Path report;

    /** --steps at most: each stage is one more pass over the clip. */
    static final int MAX_STEPS = 100;
    /** --memory at most: the line search keeps that many stress values. */
    static final int MAX_MEMORY = 1000;
    /** Weights of the inter-frame and planted-feet terms: beyond this range they drown the other terms or vanish. */
    static final double MIN_WEIGHT = 1e-6;
    static final double MAX_WEIGHT = 1e6;

    /**
     * The settings these options describe. {@code --paper} starts from the paper's literal choices
     * ({@link DgpSettings#paperLiteral()}); an option given with it changes that one choice, e.g.
     * {@code --paper --smooth 2} is the paper's method with smoothing.
     */
    DgpSettings settings() {
        Arguments.between("--steps", steps, 1, MAX_STEPS);
        Arguments.between("--memory", memory, 1, MAX_MEMORY);
        DgpSettings d = paper ? DgpSettings.defaults().paperLiteral() : DgpSettings.defaults();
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
        DgpSettings s = d.withSpg(spg).withSteps(steps);
        if (chosen("--inter-frame")) {
            s = s.withInterFrame(interFrame);
        }
        if (chosen("--warm-start")) {
            s = s.withWarmStart(warmStart);
        }
        if (chosen("--fresh-spectral-step")) {
            s = s.withCarrySpectralStep(!freshSpectralStep);
        }
        if (chosen("--transfer-check")) {
            s = s.withTransferCheck(transferCheck);
        }
        if (chosen("--chained-steps")) {
            s = s.withStageChain(chainedSteps ? StageChain.CHAINED : StageChain.GUIDED);
        }
        if (chosen("--precondition")) {
            s = s.withPrecondition(precondition);
        }
        if (delta != null) {
            nonNegative("--delta", delta);
            s = s.withDeltaUnits(delta);
        }
        if (interactionHorizon != null) {
            s = s.withInteractionHorizon(Arguments.positive("--interaction-horizon", interactionHorizon));
        }
        if (chosen("--anchor-weight")) {
            s = s.withAnchorWeight(anchorWeight(anchorWeight));
        }
        if (smooth != null) {
            nonNegative("--smooth", smooth);
            s = s.withSmoothingFrames(smooth);
        }
        if (paper && keepFeet && given("--keep-feet")) {
            s = s.withFootWeightOfTheInterFrameTerms();
        }
        if (footWeight != null) {
            s = s.withFootWeight(Arguments.between("--foot-weight", footWeight, 0, MAX_WEIGHT));
        }
        if (!keepFeet) {
            s = s.withFootWeight(0);
        }
        if (postureWeight != null) {
            s = s.withPostureWeight(Arguments.between("--posture-weight", postureWeight, 0, MAX_WEIGHT));
        }
        if (contactWeight != null) {
            s = s.withContactWeight(Arguments.between("--contact-weight", contactWeight, 0, MAX_WEIGHT));
        }
        if (chosen("--edit-reach")) {
            s = s.withEditReach(editReach);
        }
        if (chosen("--clip-floor")) {
            s = s.withClipFloor(clipFloor);
        }
        if (chosen("--transfer-twist")) {
            s = s.withTwistToTransfer(transferTwist);
        }
        Arguments.positive("--contact-threshold", contactThreshold);
        return s;
    }

    /** Whether the option's value (given or its default) applies: always, unless {@code --paper} chose it and the option was not given. */
    private boolean chosen(String option) {
        return !paper || given(option);
    }

    /** Whether the option (or its {@code --no-} form) was on the command line. */
    private boolean given(String option) {
        CommandSpec spec = mixee != null ? mixee : self;
        CommandLine line = spec.commandLine();
        return line != null && line.getParseResult() != null && line.getParseResult().hasMatchedOption(option);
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
        if (!(w >= MIN_WEIGHT && w <= MAX_WEIGHT)) {
            throw new UserError(ExitCode.USAGE, "--anchor-weight must be a number from " + Arguments.text(MIN_WEIGHT)
                    + " to " + Arguments.text(MAX_WEIGHT) + ", Nx (N times the balanced weight, N in that range, e.g. 3.5x) or 'balanced', was '"
                    + value + "'");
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
     * {@code --report}; a run on at most {@code runThreads} threads.
     */
    Retargeter retargeter(AngleTransfer transfer, Progress progress, PrintWriter summary, int runThreads) {
        DgpSettings settings = settings();
        return new DgpRetargeter(DistanceRetargeting.of(settings, transfer).withThreads(Math.max(1, runThreads)),
                ContactOptions.defaults().withThresholdFraction(contactThreshold), progress, summary, report);
    }

    /** Lower-case, hyphenated enum names. */
    static String cliName(Enum<?> e) {
        return e.name().toLowerCase(Locale.ROOT).replace('_', '-');
    }

    /**
     * The constant of {@code type} whose {@link #cliName} is {@code value}, case-insensitively, for
     * the options' converters; else a conversion error {@code expected EXPECTED, was 'VALUE'}.
     */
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
