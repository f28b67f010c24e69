package org.retarget.pipeline;

import java.util.ArrayDeque;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionException;
import java.util.concurrent.Executor;
import java.util.function.Supplier;
import org.retarget.dgp.DynDgp;
import org.retarget.dgp.FrameInstance;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * The rows of one stage as its frames are solved, {@link TwistToTransfer turned}, {@link
 * DeviationSmoothing.Trailing smoothed}, {@link ContactResolve re-solved near contact} where the
 * smoothing parted the hands, and {@link TransferFloor floored} frame by frame behind the
 * solve (the turn first, the smoothing ⌈3σ⌉ frames back): on a helper
 * thread when one is given (the second core smooths while the first solves), else on the caller's.
 * The output is the same either way, bit for bit: the same arithmetic on the same rows in the same
 * order. Frames are handed to the helper in blocks of {@value #BLOCK}; the helper only reads (and
 * turns) rows the solve has finished, and the solve reads the output only after {@link #output()} has waited for
 * the helper. The floor takes the source's and the transfer's positions the solve computed (kept
 * for the last {@value #MIN_SLOTS} frames or more; the solve waits for the helper rather than overwrite
 * positions it has not used), and the solve's intra-frame terms of those frames while they fit
 * {@value #TERMS_BUDGET_BYTES} bytes (a rig with millions of pairs: the floor sums them again).
 */
final class StageOutput {
    /** Frames handed to the helper at once. */
    static final int BLOCK = 64;
    /** Frames of positions kept at least (fewer only in shorter clips). */
    static final int MIN_SLOTS = 1024;
    /** The most the kept frames' intra-frame terms (δ and π, 16 bytes a pair) may take. */
    static final long TERMS_BUDGET_BYTES = 128L << 20;
    /** Whether the slots keep the solve's terms ({@link #TERMS_BUDGET_BYTES}). */
    private final boolean keepTerms;

    private final Skeleton target;
    private final Motion source;
    private final int channels;
    private final int frames;
    private final double[] solved;
    private final double[] out;
    /** Null without smoothing: the output is the rows as solved. */
    private final DeviationSmoothing.Trailing smoothing;
    private final TransferFloor floor;
    private final Motion base;
    private final DynDgp dgp;
    private final double[] turn;
    private final boolean clipFloor;
    private final RunFigures figures;
    /** The turn about one-child bones set to the transfer's, in each row before the smoothing (null: none). */
    private final TwistToTransfer twist;
    /** Frame t's row and the transfer's as the turn takes them (on the thread that smooths). */
    private final double[] twistRow;
    private final double[] twistTransferRow;
    /** The world-held joints' angles, written again after the smoothing (null: none). */
    private final WorldHeldAngles worldHeldAngles;
    private boolean clipFloored;
    /** The source's contact pairs for the clip floor (null: none). */
    private final Supplier<ContactHold.ContactFrames> contact;
    /** The clip floor's own solves (null: none). */
    private final Supplier<FloorSolves> solves;
    /** The solves of the touching runs of a clip the clip floor does not move ({@link ClipFloor#solvedOnRuns}; null: none). */
    private final Supplier<List<FloorSolves>> runSolves;
    /** Whether {@link #output()} re-solved touching runs after the figures were fed. */
    private boolean runsSolved;
    /** The smoothed rows near contact re-solved where the smoothing lifted the hands' contact error (null: none). */
    private final ContactResolve contactResolve;
    /** Null: everything on the caller's thread. */
    private final Executor helper;
    /** Frame t's source and transfer positions are at t mod slots. */
    private final int slots;
    private final double[][] sourcePositions;
    private final double[][] transferPositions;
    /** The frame's intra-frame terms as the solve built them (null: the floor rebuilds them); cleared once floored. */
    private final FrameInstance[] slotTerms;
    /** The frame whose positions each slot holds (a check that the helper reads what it should). */
    private final int[] slotFrame;
    private CompletableFuture<Void> pending = CompletableFuture.completedFuture(null);
    /** The blocks handed to the helper and not yet known done: their last frame and completion. */
    private final ArrayDeque<Handed> inFlight = new ArrayDeque<>();
    private int handed;
    private int floored;

    private record Handed(int last, CompletableFuture<Void> done) {
    }

    /**
     * @param base the transfer the stage started from; the smoothing's reference and the floor's
     * @param segment the cuts the smoothing does not cross (null: none)
     * @param helper the thread the smoothing runs on (null: the caller's)
     * @param figures fed the run's figures frame by frame by the floor (null: none; see
     *     {@link TransferFloor}); nothing is fed without smoothing
     * @param clipFloor whether a clip above the transfer's residual is floored at it ({@link ClipFloor})
     * @param turn the rotation of the source's positions into the target's world, for the clip floor (null: none)
     * @param twist the turn set to the transfer's in each row as solved ({@link TwistToTransfer}; null: none)
     * @param worldHeld the angles of the joints that keep the transfer's world rotation ({@link EditReach}) and of
     *     the chest held near contacts ({@link ContactHold}; null: none): derived again from the smoothed rows and
     *     at every row the floors try (its own instance: it holds buffers)
     * @param contact the source's contact pairs for the clip floor ({@link ContactHold#frames}; null: none),
     *     asked for only when the floor moves the clip
     * @param solves the clip floor's own solves ({@link FloorSolves}; null: none), asked for only when the
     *     floor moves the clip and no joint is world-held
     * @param runSolves the touching runs' solves, a tighter stop ({@link ClipFloor#solvedOnRuns}; null: none), asked
     *     for only where the smoothing's re-solve runs ({@link ContactResolve}) and the clip floor does not move the clip
     */
    StageOutput(Skeleton target, Motion source, Motion base, DynDgp dgp, double smoothingFrames, int[] segment,
            Executor helper, RunFigures figures, boolean clipFloor, double[] turn, TwistToTransfer twist,
            WorldHeldAngles worldHeld, Supplier<ContactHold.ContactFrames> contact, Supplier<FloorSolves> solves,
            Supplier<List<FloorSolves>> runSolves) {
        this.solves = solves;
        this.runSolves = runSolves;
        this.target = target;
        this.source = source;
        this.channels = target.channelCount();
        this.frames = source.frameCount();
        this.solved = new double[frames * channels];
        boolean smooth = smoothingFrames > 0;
        this.out = smooth ? new double[solved.length] : solved;
        this.smoothing = smooth ? new DeviationSmoothing.Trailing(base, smoothingFrames, segment, solved, out) : null;
        this.worldHeldAngles = worldHeld;
        this.twist = twist;
        this.twistRow = new double[twist != null ? channels : 0];
        this.twistTransferRow = new double[twistRow.length];
        this.floor = smooth ? new TransferFloor(target, dgp, figures, worldHeldAngles, base) : null;
        this.helper = smooth ? helper : null;
        this.slots = smooth ? Math.min(frames, Math.max(MIN_SLOTS, smoothing.radius() + 2 * BLOCK + 1)) : 0;
        this.sourcePositions = new double[slots][3 * source.skeleton().vertexCount()];
        this.transferPositions = new double[slots][3 * target.vertexCount()];
        this.slotTerms = new FrameInstance[slots];
        this.keepTerms = 16L * dgp.pairCount() * slots <= TERMS_BUDGET_BYTES;
        this.slotFrame = new int[slots];
        this.base = base;
        this.dgp = dgp;
        this.turn = turn;
        this.clipFloor = clipFloor;
        this.figures = smooth ? figures : null;
        ContactHold.ContactFrames near = smooth && worldHeld == null && contact != null && solves != null ? contact.get() : null;
        this.contactResolve = near != null ? ContactResolve.of(target, source, base, near, solves) : null;
        this.contact = near != null ? () -> near : contact;
    }

    /**
     * Whether {@link #output()} moved frames by the clip floor or re-solved touching runs: the figures
     * fed by the floor are then those of the rows before it.
     */
    boolean clipFloored() {
        return clipFloored || runsSolved;
    }

    /** Whether the rows are smoothed (else the output is the rows as solved). */
    boolean smooths() {
        return smoothing != null;
    }

    /** The rows as solved: frame t's row is written there before {@link #solved}(t). */
    double[] rows() {
        return solved;
    }

    /**
     * Frame {@code t}'s row is final (t = 0, 1, … in order); {@code source} are the source's
     * positions at t in the target's world, {@code transfer} the transfer's (copied); {@code terms}
     * the frame's instance from the source's positions at t − 1 and t (at t = 0 from t's alone),
     * or null (see {@link TransferFloor#floor}).
     */
    void solved(int t, double[] source, double[] transfer, FrameInstance terms) {
        if (smoothing == null) {
            twistToTransfer(t);
            return;
        }
        if (helper != null && t >= slots) {
            // frame t − slots + 1 takes frame t − slots's source positions as its previous frame's:
            // it must be floored before they are overwritten
            awaitFloored(t - slots + 1);
        }
        slotFrame[t % slots] = t;
        slotTerms[t % slots] = keepTerms ? terms : null;
        System.arraycopy(source, 0, sourcePositions[t % slots], 0, source.length);
        System.arraycopy(transfer, 0, transferPositions[t % slots], 0, transfer.length);
        if (helper == null) {
            smooth(t, t);
        } else if (t + 1 - handed >= BLOCK || t == frames - 1) {
            int from = handed;
            pending = pending.thenRunAsync(() -> smooth(from, t), helper);
            inFlight.add(new Handed(t, pending));
            handed = t + 1;
        }
    }

    /** Waits until the helper has floored frame {@code f} (smoothed once frame f + radius is added). */
    private void awaitFloored(int f) {
        int needed = Math.min(frames - 1, f + smoothing.radius());
        while (!inFlight.isEmpty()) {
            Handed first = inFlight.peekFirst();
            if (first.last() >= needed) {
                await(first.done());
                return;
            }
            // blocks finish in order: a later one's completion covers this one
            inFlight.pollFirst();
        }
    }

    /** Smooths and floors what frames {@code from} … {@code to} complete. */
    private void smooth(int from, int to) {
        for (int t = from; t <= to; t++) {
            twistToTransfer(t);
            int done = smoothing.add(t);
            for (; floored < done; floored++) {
                int f = floored;
                int previous = f == 0 ? 0 : f - 1;
                if (slotFrame[previous % slots] != previous) {
                    throw new IllegalStateException("the positions of frame " + previous
                            + " were overwritten before frame " + f + " was floored");
                }
                if (contactResolve != null) {
                    contactResolve.smoothed(f, out, solved, sourcePositions[previous % slots], sourcePositions[f % slots],
                            transferPositions[f % slots]);
                }
                if (worldHeldAngles != null) {
                    worldHeldAngles.smoothed(out, f, base);
                }
                floor.floor(f, out, solved, sourcePositions[previous % slots], sourcePositions[f % slots],
                        transferPositions[f % slots], slotTerms[f % slots]);
                // what the solve writes into this slot next waits for frame f + 1's floor
                slotTerms[f % slots] = null;
                if (contactResolve != null) {
                    contactResolve.finished(f, out);
                }
            }
        }
    }

    /** Frame t's row as solved turned to the transfer's ({@link TwistToTransfer}), in place. */
    private void twistToTransfer(int t) {
        if (twist == null) {
            return;
        }
        System.arraycopy(solved, t * channels, twistRow, 0, channels);
        base.copyFrame(t, twistTransferRow);
        twist.apply(twistRow, twistTransferRow);
        System.arraycopy(twistRow, 0, solved, t * channels, channels);
    }

    /**
     * The stage's output once every frame is solved: the correction over the transfer smoothed,
     * no frame's intra-frame error lifted above the transfer's where the solve kept it below; with
     * the clip floor, a clip whose error is then above the transfer's floored at it ({@link ClipFloor},
     * on the caller's thread: it needs every frame; a frame it puts back on its ramp may end above
     * its own transfer frame's error, the clip not); else the touching runs solved on where that keeps
     * the hands better ({@link ClipFloor#solvedOnRuns}).
     */
    Motion output() {
        await(pending);
        // the figures fed by the floor already say whether the clip is above the transfer
        if (clipFloor && (figures == null || figures.residual() > figures.transferResidual())) {
            // the floor re-solves its rows near contact itself: it starts from the rows before the smoothing's re-solve
            double[] unresolved = contactResolve != null ? contactResolve.unresolved(out) : null;
            double[] rows = unresolved != null ? unresolved : out;
            boolean moved = ClipFloor.apply(rows, base, source, dgp, turn, worldHeldAngles, contact, solves) > 0;
            // rows the floor leaves alone are at most the transfer's: the output then drops the re-solve too
            if (rows != out) {
                System.arraycopy(rows, 0, out, 0, out.length);
            }
            clipFloored = moved || rows != out;
        }
        if (clipFloor && !clipFloored && contactResolve != null && runSolves != null) {
            runsSolved = ClipFloor.solvedOnRuns(out, base, source, dgp, turn, contact.get(), contactResolve.spread(),
                    runSolves.get()) > 0;
        }
        return Motion.ofOwned(target, source.frameTimeSeconds(), frames, out);
    }

    /** Waits for {@code done}, rethrowing what the helper threw. */
    private static void await(CompletableFuture<Void> done) {
        try {
            done.join();
        } catch (CompletionException e) {
            if (e.getCause() instanceof RuntimeException r) {
                throw r;
            }
            if (e.getCause() instanceof Error r) {
                throw r;
            }
            throw e;
        }
    }
}
