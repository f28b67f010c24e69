package org.retarget.pipeline;

import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionException;
import java.util.concurrent.Executor;
import org.retarget.dgp.DynDgp;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * The rows of one stage as its frames are solved, {@link DeviationSmoothing.Trailing smoothed} and
 * {@link TransferFloor floored} frame by frame behind the solve, ⌈3σ⌉ frames back: on a helper
 * thread when one is given (the second core smooths while the first solves), else on the caller's.
 * The output is the same either way, bit for bit: the same arithmetic on the same rows in the same
 * order. Frames are handed to the helper in blocks of {@value #BLOCK}; the helper only reads rows
 * the solve has finished, and the solve reads the output only after {@link #output()} has waited for
 * the helper.
 */
final class StageOutput {
    /** Frames handed to the helper at once. */
    static final int BLOCK = 64;

    private final Skeleton target;
    private final Motion source;
    private final int channels;
    private final int frames;
    private final double[] solved;
    private final double[] out;
    /** Null without smoothing: the output is the rows as solved. */
    private final DeviationSmoothing.Trailing smoothing;
    private final TransferFloor floor;
    /** Null: everything on the caller's thread. */
    private final Executor helper;
    private CompletableFuture<Void> pending = CompletableFuture.completedFuture(null);
    private int handed;
    private int floored;

    /**
     * @param base the transfer the stage started from; the smoothing's reference and the floor's
     * @param segment the cuts the smoothing does not cross (null: none)
     * @param turn the rotation of the source's positions into the target's world (null: none)
     * @param helper the thread the smoothing runs on (null: the caller's)
     * @param figures fed the run's figures frame by frame by the floor (null: none; see
     *     {@link TransferFloor}); nothing is fed without smoothing
     */
    StageOutput(Skeleton target, Motion source, Motion base, DynDgp dgp, double smoothingFrames, int[] segment,
            double[] turn, Executor helper, RunFigures figures) {
        this.target = target;
        this.source = source;
        this.channels = target.channelCount();
        this.frames = source.frameCount();
        this.solved = new double[frames * channels];
        boolean smooth = smoothingFrames > 0;
        this.out = smooth ? new double[solved.length] : solved;
        this.smoothing = smooth ? new DeviationSmoothing.Trailing(base, smoothingFrames, segment, solved, out) : null;
        this.floor = smooth ? new TransferFloor(base, source, dgp, turn, figures) : null;
        this.helper = smooth ? helper : null;
    }

    /** The rows as solved: frame t's row is written there before {@link #solved}(t). */
    double[] rows() {
        return solved;
    }

    /** Frame {@code t}'s row is final (t = 0, 1, … in order). */
    void solved(int t) {
        if (smoothing == null) {
            return;
        }
        if (helper == null) {
            smooth(t, t);
        } else if (t + 1 - handed >= BLOCK || t == frames - 1) {
            int from = handed;
            pending = pending.thenRunAsync(() -> smooth(from, t), helper);
            handed = t + 1;
        }
    }

    /** Smooths and floors what frames {@code from} … {@code to} complete. */
    private void smooth(int from, int to) {
        for (int t = from; t <= to; t++) {
            int done = smoothing.add(t);
            for (; floored < done; floored++) {
                floor.floor(floored, out, solved);
            }
        }
    }

    /**
     * The stage's output once every frame is solved: the correction over the transfer smoothed,
     * no frame's intra-frame error lifted above the transfer's where the solve kept it below.
     */
    Motion output() {
        try {
            pending.join();
        } catch (CompletionException e) {
            if (e.getCause() instanceof RuntimeException r) {
                throw r;
            }
            if (e.getCause() instanceof Error r) {
                throw r;
            }
            throw e;
        }
        return Motion.ofOwned(target, source.frameTimeSeconds(), frames, out);
    }
}
