package org.retarget.pipeline;

import java.util.Arrays;
import java.util.OptionalDouble;
import java.util.stream.IntStream;

import org.retarget.dgp.DynDgp;
import org.retarget.dgp.FrameInstance;
import org.retarget.dgp.Stress;
import org.retarget.skeleton.Skeleton;
import org.retarget.solve.BoxProjection;
import org.retarget.solve.Objective;
import org.retarget.solve.SpgOptions;
import org.retarget.solve.SpgResult;
import org.retarget.solve.SpgSolver;
import org.retarget.solve.StopReason;

/**
 * The solve of one frame: SPG ({@link SpgSolver}) on (σ_t(θ) + μ‖θ − θ_transfer‖²) / Σπδ² over the
 * target's rotation channels, in the box θ0 ± π, where
 * <ul>
 * <li>σ_t is the stress of the frame's terms (Section IV), divided by their Σ π δ² so that the stop
 *     floors of {@link SpgOptions} are in units of the body's size;</li>
 * <li>μ = {@link #PROXIMAL} × height² across rigs, 0 on one tree: the proximal term (not in the
 *     paper) holds the directions no distance sees (a twist about a bone with nothing off its axis)
 *     at the transfer's;</li>
 * <li>joints with no vertex of the instance below them ({@link #pinnedVariables}), and on one tree
 *     with {@link DgpSettings#editReach()} the joints the edit does not reach ({@link EditReach}), are
 *     held at the transfer's angles;</li>
 * <li>the step is scaled per angle by the inverse kinematic diagonal ({@link #preconditioner}) when
 *     {@link DgpSettings#precondition()}, recomputed at restarts and every
 *     {@value #PRECONDITIONER_PERIOD} frames;</li>
 * <li>the spectral step λ of the previous solve starts the next one when
 *     {@link DgpSettings#carrySpectralStep()} (after {@link #resetSpectralStep}, SPG2's own λ0: the stage loop resets it at each restart);</li>
 * <li>with {@link DgpSettings#transferCheck()} a frame t &gt; 0 starts from the transfer's angles
 *     when σ_t is lower there than at θ0 (two evaluations, counted);</li>
 * <li>the terms no free variable moves are summed once per frame, at the transfer's positions
 *     ({@link MovingTerms}); the stress evaluates the others.</li>
 * </ul>
 * Its buffers are reused from frame to frame.
 */
final class FrameSolver {
    /** The proximal weight across rigs, per squared target height. */
    static final double PROXIMAL = 3e-2;

    /** The preconditioner is recomputed at restarts and every this many frames. */
    static final int PRECONDITIONER_PERIOD = 32;

    /** What one frame's solve gives: the angles (one per variable), σ_t there and the work done. */
    record Solution(double[] theta, double stress, int iterations, int evaluations, StopReason stopReason) {
    }

    private final boolean transferCheck;
    private final boolean carrySpectralStep;
    private final Stress stress;
    /** The stress of the whole frame, for the preconditioner when {@link #moving} leaves terms out. */
    private final Stress wholeStress;
    private final MovingTerms moving;
    /** The value of the terms {@link #moving} left out of {@link #stress} this frame. */
    private double constantStress;
    private final SpgSolver solver;
    private final Objective freeObjective = this::freeObjective;
    /** The variables not pinned: SPG runs over these (a pinned one's step is 0, its sums' terms ±0). */
    private final int[] free;
    private final double[] fullTheta;
    private final double[] fullGradient;
    private final double[] freeStart;
    private final double[] freeLower;
    private final double[] freeUpper;
    private final double[] freeScale;
    private final int[] columns;
    private final boolean[] pinned;
    private final double mu;
    private final double[] scale;
    private final double[] proximalCentre;
    private final double[] lower;
    private final double[] upper;
    private final double[] transferTheta;
    private final double[] scratchGradient;
    /** The frame's Σ π δ². */
    private double frameScale = 1;
    /** The spectral step carried to the next solve; empty: SPG2's own initial step. */
    private OptionalDouble lambda = OptionalDouble.empty();

    /**
     * @param instanceVertices the target vertices of the instance ({@link DynDgp#targetVertices()})
     * @param acrossRigs whether the proximal term is on
     * @param heldJoints per target joint, whether it keeps the transfer's rotation; null: none
     * @param worldHeldJoints per target joint, whether it keeps the transfer's world rotation
     *     ({@link Stress}'s world-held vertices; among {@code heldJoints}); null: none
     */
    FrameSolver(DgpSettings settings, SpgOptions spg, Skeleton target, int[] instanceVertices, boolean acrossRigs,
            boolean[] heldJoints, boolean[] worldHeldJoints) {
        this.transferCheck = settings.transferCheck();
        this.carrySpectralStep = settings.carrySpectralStep();
        this.stress = new Stress(target, worldHeldJoints);
        this.solver = new SpgSolver(spg);
        this.columns = stress.variableColumns();
        int n = columns.length;
        this.pinned = pinnedVariables(target, columns, instanceVertices, heldJoints);
        this.moving = MovingTerms.of(target, columns, pinned);
        this.wholeStress = settings.precondition() ? new Stress(target, worldHeldJoints) : null;
        this.mu = acrossRigs ? PROXIMAL * target.height() * target.height() : 0;
        this.scale = settings.precondition() ? new double[n] : null;
        this.proximalCentre = new double[n];
        this.lower = new double[n];
        this.upper = new double[n];
        this.transferTheta = new double[n];
        this.scratchGradient = new double[n];
        this.free = IntStream.range(0, n).filter(j -> !pinned[j]).toArray();
        this.fullTheta = new double[n];
        this.fullGradient = new double[n];
        this.freeStart = new double[free.length];
        this.freeLower = new double[free.length];
        this.freeUpper = new double[free.length];
        this.freeScale = scale != null ? new double[free.length] : null;
    }

    /** The channel column of each variable, ascending. */
    int[] columns() {
        return columns;
    }

    /** The next solve starts from SPG2's own initial step (a restart). */
    void resetSpectralStep() {
        lambda = OptionalDouble.empty();
    }

    /**
     * Fixes frame t's box around {@code theta0} (modified: pinned variables are set to the
     * transfer's angles) and the proximal centre; {@code transferRow} is the transfer's channel row.
     */
    void prepare(double[] transferRow, double[] theta0) {
        for (int j = 0; j < columns.length; j++) {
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
    }

    /**
     * Solves frame {@code t} with {@code terms} from {@code theta0} (after {@link #prepare});
     * {@code transferRow} holds the channel values of the non-variables (position channels),
     * {@code transferPositions} the transfer's positions of the frame (three per target vertex);
     * {@code restart} recomputes the preconditioner (the spectral step is reset by {@link #resetSpectralStep}).
     */
    Solution solve(int t, FrameInstance terms, double[] transferRow, double[] transferPositions, double[] theta0,
            boolean restart) {
        FrameInstance moved = moving.of(terms, transferPositions);
        constantStress = moving.constant();
        stress.setFrame(moved, transferRow);
        double den = DynDgp.weightedTargetSquares(terms);
        frameScale = den > 0 ? den : 1;
        int extraEvaluations = 0;
        if (t > 0 && transferCheck) {
            // escape a basin that has become worse than the baseline: start from the transfer angles
            // when they have the lower stress (two evaluations, counted)
            for (int j = 0; j < columns.length; j++) {
                transferTheta[j] = transferRow[columns[j]];
            }
            if (stress.valueAndGradient(transferTheta, scratchGradient)
                    < stress.valueAndGradient(theta0, scratchGradient)) {
                System.arraycopy(transferTheta, 0, theta0, 0, columns.length);
                for (int j = 0; j < columns.length; j++) {
                    if (!pinned[j]) {
                        lower[j] = theta0[j] - Math.PI;
                        upper[j] = theta0[j] + Math.PI;
                    }
                }
            }
            extraEvaluations = 2;
        }
        if (scale != null && (restart || t % PRECONDITIONER_PERIOD == 0)) {
            // the terms left out move no free variable, but they weigh in max H
            Stress whole = stress;
            if (moved != terms) {
                whole = wholeStress;
                whole.setFrame(terms, transferRow);
            }
            preconditioner(whole, theta0, 2 * mu, scale);
        }
        // SPG over the free variables alone: the same iterations as over all of them, bit for bit (a
        // pinned variable's step is 0, its box being a point, so it adds ±0 to every sum of SPG's)
        for (int i = 0; i < free.length; i++) {
            int j = free[i];
            freeStart[i] = theta0[j];
            freeLower[i] = lower[j];
            freeUpper[i] = upper[j];
            if (scale != null) {
                freeScale[i] = scale[j];
            }
        }
        System.arraycopy(theta0, 0, fullTheta, 0, fullTheta.length);
        SpgResult r = solver.minimize(freeObjective, BoxProjection.of(freeLower, freeUpper), freeStart,
                carrySpectralStep ? lambda : OptionalDouble.empty(), freeScale);
        double[] theta = theta0.clone();
        double[] x = r.x();
        for (int i = 0; i < free.length; i++) {
            theta[free[i]] = x[i];
        }
        if (carrySpectralStep) {
            lambda = OptionalDouble.of(r.lastSpectralStep());
        }
        // the reported stress is the frame's own, not divided by Σπδ²
        return new Solution(theta, r.value() * frameScale, r.iterations(), r.evaluations() + extraEvaluations,
                r.stopReason());
    }

    /** {@link #objective} of the free variables, the pinned ones at the frame's start. */
    private double freeObjective(double[] x, double[] gradient) {
        for (int i = 0; i < free.length; i++) {
            fullTheta[free[i]] = x[i];
        }
        double f = objective(fullTheta, fullGradient);
        for (int i = 0; i < free.length; i++) {
            gradient[i] = fullGradient[free[i]];
        }
        return f;
    }

    /** (σ_t(θ) + μ‖θ − θ_transfer‖²) / Σπδ², with its gradient (exact for the free variables). */
    private double objective(double[] theta, double[] gradient) {
        double f = stress.valueAndGradient(theta, gradient) + constantStress;
        if (mu != 0) {
            for (int j = 0; j < theta.length; j++) {
                double d = Angles.wrap(theta[j] - proximalCentre[j]);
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

    /**
     * The diagonal D of preconditioned SPG at the frame's start θ0: D_j = 1 / max(H_j, φ·max H),
     * H the stress's kinematic diagonal ({@link Stress#kinematicDiagonal}) plus
     * {@code extra} (the proximal term's curvature), φ = {@link DgpSettings#PRECONDITIONER_FLOOR}.
     * Only the ratios matter: the spectral step sets the scale.
     */
    static void preconditioner(Stress stress, double[] theta0, double extra, double[] scale) {
        stress.kinematicDiagonal(theta0, scale);
        double max = 0;
        for (int j = 0; j < scale.length; j++) {
            scale[j] += extra;
            max = Math.max(max, scale[j]);
        }
        double floor = DgpSettings.PRECONDITIONER_FLOOR * max;
        for (int j = 0; j < scale.length; j++) {
            scale[j] = floor > 0 ? 1 / Math.max(scale[j], floor) : 1;
        }
    }

    /**
     * The variables (rotation channels in {@code columns}) of joints with no vertex of the instance
     * ({@code vertices}) strictly below them: their gradient is identically 0, and a spectral step
     * grown in flat directions would move them by rounding noise times a huge λ. On one tree no
     * joint is pinned so (every vertex is in the instance and every joint has a child). The joints
     * {@code held} (null: none) are pinned too.
     */
    static boolean[] pinnedVariables(Skeleton target, int[] columns, int[] vertices, boolean[] held) {
        int n = target.vertexCount();
        boolean[] pinnedJoint = new boolean[n];
        Arrays.fill(pinnedJoint, true);
        for (int v : vertices) {
            for (int p = target.parent(v); p >= 0 && pinnedJoint[p]; p = target.parent(p)) {
                pinnedJoint[p] = false;
            }
        }
        for (int v = 0; v < n && held != null; v++) {
            pinnedJoint[v] |= held[v];
        }
        return ofJoints(target, columns, pinnedJoint);
    }

    /** Per variable (rotation channel in {@code columns}), whether its joint is one of {@code joints}. */
    private static boolean[] ofJoints(Skeleton target, int[] columns, boolean[] joints) {
        int[] joint = jointsOf(target, columns);
        boolean[] of = new boolean[columns.length];
        for (int j = 0; j < columns.length; j++) {
            of[j] = joints[joint[j]];
        }
        return of;
    }

    /** The joint of each channel column of {@code columns} (ascending). */
    static int[] jointsOf(Skeleton target, int[] columns) {
        int[] joint = new int[columns.length];
        int v = 0;
        for (int j = 0; j < columns.length; j++) {
            while (target.channelStart(v) + target.channelCount(v) <= columns[j]) {
                v++;
            }
            joint[j] = v;
        }
        return joint;
    }

}
