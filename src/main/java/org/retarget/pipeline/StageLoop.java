package org.retarget.pipeline;

import java.util.Arrays;
import org.retarget.dgp.DynDgp;
import org.retarget.dgp.FrameInstance;
import org.retarget.dgp.Stress;
import org.retarget.skeleton.Correspondence;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;
import org.retarget.solve.BoxProjection;
import org.retarget.solve.Objective;
import org.retarget.solve.SpgOptions;
import org.retarget.solve.SpgResult;
import org.retarget.solve.SpgSolver;

/**
 * The frame loop of one stage of {@link DistanceRetargeting}: {@link #frame(int)} solves frame t
 * (t = 0, 1, … in order), {@link #output()} smooths and returns what was solved. This is the one
 * stateful object of the method: it carries the previous frame's solution, positions and spectral
 * step from one call to the next, and its buffers are reused (no allocation per frame beyond the
 * frame's instance).
 *
 * <p>Frame t: the instance from the source's positions ({@link DynDgp#firstFrame} at a restart, else
 * {@link DynDgp#nextFrame} tied to the solved frame t − 1) plus the planted feet; the start θ0 from
 * the guide's angles at a restart, else the warm start of {@link WarmStart}; the box θ0 ± π, joints
 * with nothing of the instance below them pinned at the transfer; then SPG on σ_t / Σπδ² (plus the
 * proximal term across rigs), preconditioned when the settings say so.
 */
final class StageLoop {
    private final DgpSettings settings;
    private final Motion source;
    private final Skeleton target;
    private final DynDgp dgp;
    private final Motion base;
    private final Motion guide;
    private final FrameLog log;
    /** Called with each frame's terms and the source, solved and transfer positions (null: none). */
    private final FrameMeasure measure;

    private final int channels;
    private final int n;
    private final int[] columns;
    private final boolean[] pinned;
    private final int[] segment;
    private final double[] turn;
    private final PlantedFeet feet;
    private final int[] footTarget;
    private final double footWeight;
    private final double mu;
    private final double momentum;

    private final Stress stress;
    private final SpgSolver solver;
    private final Objective objective;
    private final ForwardKinematics sourceFk;
    private final ForwardKinematics targetFk;
    private final double[] out;

    private final double[] theta0;
    private final double[] proximalCentre;
    private final double[] lower;
    private final double[] upper;
    private final double[] transferTheta;
    private final double[] scratchGradient;
    private final double[] scale;
    private final double[] previousTheta;
    private final double[] correction;
    private final double[] previousCorrection;
    private final double[] baseRow;
    private final double[] solvedPrevious;
    private final double[] basePositions;
    private double[] sourceRow;
    private double[] previousSourceRow;
    /** The transfer's row of the frame (baseRow before the solution is written into it). */
    private final double[] transferRow;
    private double[] guideRow;
    private double[] previousGuideRow;
    private double[] x;
    private double[] previousX;
    /** The frame's Σ π δ²: the stress is divided by it, so that stop floors are in units of the body's size. */
    private double frameScale = 1;
    private double lambda = Double.NaN;
    private int sinceRestart;

    /** What the loop reports per frame when the figures are taken inside it. */
    @FunctionalInterface
    interface FrameMeasure {
        void frame(int t, FrameInstance terms, double[] source, double[] solved, double[] transfer);
    }

    /**
     * @param dgp the instance from {@code source}'s skeleton to {@code target} along {@code map}
     * @param base the transfer: pinned joints, the proximal centre, feet and position channels
     * @param guide the angles a restart starts from and whose change the warm start follows
     *     (the transfer, or stage K − 1's output for the last stage of {@link StageChain#GUIDED})
     * @param sourceUp the source's up axis; across rigs the source positions are turned into the
     *     character's world ({@link PoseTransfer#upRotation}) before they make the instance
     */
    StageLoop(DgpSettings settings, SpgOptions spg, Motion source, Skeleton target, DynDgp dgp, Motion base,
            Motion guide, Correspondence map, int sourceUp, int targetUp, FrameLog log, FrameMeasure measure) {
        this.settings = settings;
        this.source = source;
        this.target = target;
        this.dgp = dgp;
        this.base = base;
        this.guide = guide;
        this.log = log;
        this.measure = measure;
        boolean acrossRigs = !map.isIdentity();
        this.channels = target.channelCount();
        this.footWeight = Double.isNaN(settings.footWeight()) ? dgp.anchorWeight() : settings.footWeight();
        this.turn = acrossRigs && sourceUp != targetUp ? PoseTransfer.upRotation(sourceUp, targetUp) : null;
        this.feet = footWeight > 0 ? PlantedFeet.of(source, sourceUp) : null;
        this.footTarget = feet == null ? new int[0] : new int[feet.count()];
        for (int i = 0; i < footTarget.length; i++) {
            footTarget[i] = map.targetOf(feet.vertex(i));
        }
        this.stress = new Stress(target);
        this.solver = new SpgSolver(spg);
        this.columns = stress.variableColumns();
        this.n = columns.length;
        this.theta0 = new double[n];
        this.proximalCentre = new double[n];
        // across rigs: a proximal term μ‖θ − θ_transfer‖² (not in the paper) holds the directions no
        // distance sees (a twist about a bone with nothing off its axis) at the transfer's; on one tree none
        this.mu = acrossRigs ? DistanceRetargeting.PROXIMAL * target.height() * target.height() : 0;
        this.objective = this::objective;
        this.pinned = DistanceRetargeting.pinnedVariables(target, columns, dgp.targetVertices());
        this.segment = acrossRigs ? DeviationSmoothing.segments(base) : null;
        this.sourceFk = new ForwardKinematics(source.skeleton());
        this.targetFk = new ForwardKinematics(target);
        this.out = new double[source.frameCount() * channels];
        this.sourceRow = new double[source.skeleton().channelCount()];
        this.previousSourceRow = new double[sourceRow.length];
        this.baseRow = new double[channels];
        this.transferRow = new double[channels];
        this.guideRow = new double[channels];
        this.previousGuideRow = new double[channels];
        this.x = new double[3 * source.skeleton().vertexCount()];
        this.previousX = new double[x.length];
        this.solvedPrevious = new double[3 * target.vertexCount()];
        this.basePositions = new double[solvedPrevious.length];
        this.previousTheta = new double[n];
        this.correction = new double[n];
        this.previousCorrection = new double[n];
        this.momentum = settings.warmStart().correctionMomentum();
        this.scale = settings.precondition() ? new double[n] : null;
        this.lower = new double[n];
        this.upper = new double[n];
        this.transferTheta = new double[n];
        this.scratchGradient = new double[n];
    }

    /** (σ_t(θ) + μ‖θ − θ_transfer‖²) / Σπδ², with its gradient. */
    private double objective(double[] theta, double[] gradient) {
        double f = stress.valueAndGradient(theta, gradient);
        if (mu != 0) {
            for (int j = 0; j < theta.length; j++) {
                double d = DistanceRetargeting.wrap(theta[j] - proximalCentre[j]);
                f += mu * d * d;
                gradient[j] += 2 * mu * d;
            }
        }
        double inv = 1 / frameScale;
        for (int j = 0; j < theta.length; j++) {
            gradient[j] *= inv;
        }
        return f * inv;
    }

    /** Solves frame {@code t}; frames come in order 0, 1, 2, …. */
    void frame(int t) {
        source.copyFrame(t, sourceRow);
        base.copyFrame(t, baseRow);
        System.arraycopy(baseRow, 0, transferRow, 0, channels);
        guide.copyFrame(t, guideRow);
        System.arraycopy(sourceFk.compute(sourceRow).positions(), 0, x, 0, x.length);
        DistanceRetargeting.turn(turn, x);
        System.arraycopy(targetFk.compute(baseRow).positions(), 0, basePositions, 0, basePositions.length);
        // across rigs a cut (the T-pose first frame of many CMU files, a jump between takes) starts
        // over like frame 0: tied to the frame before it, the solution would carry that pose's
        // deviation from the transfer for dozens of frames
        boolean restart = t == 0 || (segment != null && segment[t] != segment[t - 1]);
        FrameInstance terms = restart ? start() : warmStart(t);
        if (feet != null) {
            terms = DistanceRetargeting.withPlantedFeet(terms, feet, footTarget, t, basePositions, footWeight);
        }
        for (int j = 0; j < n; j++) {
            proximalCentre[j] = transferRow[columns[j]];
            if (pinned[j]) {
                // nothing below this joint is in the instance: it stays where the transfer puts it
                theta0[j] = transferRow[columns[j]];
                lower[j] = theta0[j];
                upper[j] = theta0[j];
            } else {
                lower[j] = theta0[j] - Math.PI;
                upper[j] = theta0[j] + Math.PI;
            }
        }
        boolean repeated = t > 0 && Arrays.equals(sourceRow, previousSourceRow);
        if (repeated) {
            // the same input frame: the same output frame (a fresh solve would only carry on
            // descending from where the last one stopped, and a held pose would creep)
            log.record(t, log.stress(t - 1), 0, 0, null);
            for (int j = 0; j < n; j++) {
                baseRow[columns[j]] = previousTheta[j];
            }
        } else {
            solve(t, terms, restart);
        }
        System.arraycopy(baseRow, 0, out, t * channels, channels);
        if (!repeated) {
            System.arraycopy(targetFk.compute(baseRow).positions(), 0, solvedPrevious, 0, solvedPrevious.length);
        }
        if (measure != null) {
            measure.frame(t, terms, x, solvedPrevious, basePositions);
        }
        double[] swap = previousX;
        previousX = x;
        x = swap;
        swap = previousSourceRow;
        previousSourceRow = sourceRow;
        sourceRow = swap;
        swap = previousGuideRow;
        previousGuideRow = guideRow;
        guideRow = swap;
    }

    /** A restart: θ0 = the guide's angles, the first-frame instance, SPG2's own initial step. */
    private FrameInstance start() {
        for (int j = 0; j < n; j++) {
            theta0[j] = guideRow[columns[j]];
        }
        lambda = Double.NaN;
        return dgp.firstFrame(x);
    }

    /** θ0 of {@link WarmStart} and the instance tied to the solved frame t − 1. */
    private FrameInstance warmStart(int t) {
        boolean follow = settings.warmStart() != WarmStart.PLAIN;
        for (int j = 0; j < n; j++) {
            // the guide's change of angle: on one tree the source's own
            double change = follow ? DistanceRetargeting.wrap(guideRow[columns[j]] - previousGuideRow[columns[j]]) : 0;
            theta0[j] = previousTheta[j] + change;
            if (sinceRestart >= 2) {
                double trend = momentum * (correction[j] - previousCorrection[j]);
                theta0[j] += Math.max(-WarmStart.MAX_TREND, Math.min(WarmStart.MAX_TREND, trend));
            }
        }
        return dgp.nextFrame(previousX, x, solvedPrevious, basePositions);
    }

    /** SPG on frame t from θ0; writes the solution into baseRow, previousTheta and the correction. */
    private void solve(int t, FrameInstance terms, boolean restart) {
        stress.setFrame(terms, baseRow);
        double den = DynDgp.weightedTargetSquares(terms);
        frameScale = den > 0 ? den : 1;
        int extraEvaluations = 0;
        if (t > 0 && settings.transferCheck()) {
            // escape a basin that has become worse than the baseline: start from the transfer angles
            // when they have the lower stress (two evaluations, counted)
            for (int j = 0; j < n; j++) {
                transferTheta[j] = baseRow[columns[j]];
            }
            if (stress.valueAndGradient(transferTheta, scratchGradient)
                    < stress.valueAndGradient(theta0, scratchGradient)) {
                System.arraycopy(transferTheta, 0, theta0, 0, n);
                for (int j = 0; j < n; j++) {
                    if (!pinned[j]) {
                        lower[j] = theta0[j] - Math.PI;
                        upper[j] = theta0[j] + Math.PI;
                    }
                }
            }
            extraEvaluations = 2;
        }
        if (scale != null && (restart || t % DistanceRetargeting.PRECONDITIONER_PERIOD == 0)) {
            DistanceRetargeting.preconditioner(stress, theta0, 2 * mu, scale);
        }
        SpgResult r = solver.minimize(objective, BoxProjection.of(lower, upper), theta0,
                settings.carrySpectralStep() ? lambda : Double.NaN, scale);
        if (settings.carrySpectralStep()) {
            lambda = r.lastSpectralStep();
        }
        // the report's stress is the frame's own, not divided by Σπδ²
        log.record(t, r.value() * frameScale, r.iterations(), r.evaluations() + extraEvaluations, r.stopReason());
        double[] theta = r.x();
        for (int j = 0; j < n; j++) {
            // the same rotation, written next to the transfer's angle (no drift by 2π)
            double reference = transferRow[columns[j]];
            previousTheta[j] = reference + DistanceRetargeting.wrap(theta[j] - reference);
            baseRow[columns[j]] = previousTheta[j];
            previousCorrection[j] = correction[j];
            correction[j] = previousTheta[j] - guideRow[columns[j]];
        }
        sinceRestart = restart ? 1 : sinceRestart + 1;
    }

    /** The stage's output, its correction over the transfer {@link DeviationSmoothing smoothed}. */
    Motion output() {
        DeviationSmoothing.smoothInPlace(out, base, settings.smoothingFrames(), segment);
        return Motion.ofOwned(target, source.frameTimeSeconds(), source.frameCount(), out);
    }
}
