package org.retarget.pipeline;

import java.util.Optional;
import org.retarget.solve.StopReason;

/**
 * What the solver did on every frame of a {@link DistanceRetargeting} run, in parallel arrays
 * indexed by frame (owned by this object; the getters read single entries). Iterations and
 * evaluations are summed over the stages of {@code --steps} and the clip floor's own solves of the
 * frame ({@link FloorSolves}); stress and stop reason are the last
 * stage's; residuals are measured against the one-stage instance from the source to the final
 * target (so they compare with plain transfer).
 */
public final class FrameLog {
    private final double[] stress;
    private final double[] residual;
    private final double[] transferResidual;
    private final int[] iterations;
    private final int[] evaluations;
    private final StopReason[] stopReason;
    /** Per stop of {@link ClipFloor#RUN_STOP_FACTORS}, the frames the touching runs' solves re-solved. */
    private final int[] touchingRunResolves = new int[ClipFloor.RUN_STOP_FACTORS.size()];

    FrameLog(int frames) {
        this.stress = new double[frames];
        this.residual = new double[frames];
        this.transferResidual = new double[frames];
        this.iterations = new int[frames];
        this.evaluations = new int[frames];
        this.stopReason = new StopReason[frames];
    }

    public int frameCount() {
        return stress.length;
    }

    /** σ_t at the solution of the last stage (a repeated frame: the previous frame's value). */
    public double stress(int t) {
        return stress[t];
    }

    /** sqrt(Σ π (d − δ)² / Σ π δ²) of the output's frame t over the intra-frame pairs. */
    public double residual(int t) {
        return residual[t];
    }

    /** The same residual for the angle-transfer motion. */
    public double transferResidual(int t) {
        return transferResidual[t];
    }

    /** SPG iterations on frame t, summed over stages and the clip floor's solves. */
    public int iterations(int t) {
        return iterations[t];
    }

    /** Stress+gradient evaluations on frame t, summed over stages and the clip floor's solves. */
    public int evaluations(int t) {
        return evaluations[t];
    }

    /**
     * Why the last stage's solve of frame t stopped; empty when the frame was {@link #repeated}.
     */
    public Optional<StopReason> stopReason(int t) {
        return Optional.ofNullable(stopReason[t]);
    }

    /**
     * Whether the last stage repeated the previous output frame without a solve (frame t's source
     * repeated the previous frame's channel values).
     */
    public boolean repeated(int t) {
        return stopReason[t] == null;
    }

    /** Frame t was solved: σ_t at the solution, the solver's work and why it stopped. */
    void solved(int t, double value, int iter, int eval, StopReason reason) {
        stress[t] = value;
        iterations[t] += iter;
        evaluations[t] += eval;
        stopReason[t] = reason;
    }

    /** The clip floor solved frame t once more ({@link FloorSolves}): the solver's work. */
    void floorSolved(int t, int iter, int eval) {
        iterations[t] += iter;
        evaluations[t] += eval;
    }

    /**
     * How many frames the touching runs' solve at the {@code stop}-th stop (0: the loosest) re-solved,
     * summed over the stages ({@link ClipFloor#solvedOnRuns}).
     */
    public int touchingRunResolves(int stop) {
        return touchingRunResolves[stop];
    }

    /** The touching runs' solve at the {@code stop}-th stop re-solved {@code frames} frames more. */
    void touchingRunResolved(int stop, int frames) {
        touchingRunResolves[stop] += frames;
    }

    /** Frame t repeated frame t − 1's output: its stress, no work. */
    void repeated(int t, double value) {
        stress[t] = value;
        stopReason[t] = null;
    }

    void residuals(int t, double dgp, double transfer) {
        residual[t] = dgp;
        transferResidual[t] = transfer;
    }
}
