package org.retarget.pipeline;

import java.util.Arrays;
import java.util.List;
import java.util.concurrent.Executor;
import java.util.function.Supplier;
import org.retarget.dgp.DynDgp;
import org.retarget.dgp.FrameInstance;
import org.retarget.skeleton.Correspondence;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;
import org.retarget.solve.SpgOptions;

/**
 * The frame loop of one stage of {@link DistanceRetargeting}: {@link #frame(int)} solves frame t
 * (t = 0, 1, … in order), {@link #output()} smooths and returns what was solved. This is the one
 * stateful object of the method: it carries the previous frame's source and solved positions from one
 * call to the next; its parts carry the rest ({@link WarmStartPredictor}: the previous solution;
 * {@link FrameSolver}: the spectral step).
 *
 * <p>Frame t: the instance from the source's positions ({@link DynDgp#firstFrame} at a restart, else
 * {@link DynDgp#nextFrame} tied to the solved frame t − 1), on one tree with its contact pairs
 * weighted up ({@link ContactTerms}), plus the planted feet ({@link FootTerms}) and, on one tree, the
 * posture terms ({@link PostureTerms});
 * the start θ0 from the guide's angles at a restart, else the {@link WarmStartPredictor}'s; then
 * {@link FrameSolver}. A restart is frame 0 and, across rigs, the first frame after a cut
 * ({@link DeviationSmoothing#segments}: the T-pose first frame of many CMU files, a jump between
 * takes), which would otherwise carry that pose's deviation from the transfer for dozens of frames; on
 * one tree as across rigs the smoothing does not average across a cut (a T-pose frame's deviation
 * would bend the first frames of the take: a one-frame pop at frame 2). A
 * frame whose source channel values equal the previous frame's, bit for bit, repeats the previous
 * output frame without a solve (0 evaluations): a fresh solve would carry on descending from where the
 * last one stopped, and a held pose would creep.
 */
final class StageLoop {
    private final Motion source;
    private final Skeleton target;
    private final DynDgp dgp;
    /** {@link #dgp} with the settings' horizon of the interaction distance: the instance the frames are solved on. */
    private final DynDgp solveInstance;
    private final Motion base;
    private final Motion guide;
    private final FrameLog log;
    /** The touching runs' solves, one per stop, once {@link #output()} asked for them (null: not asked). */
    private List<FloorSolves> touchingRunSolves;

    private final FrameSolver solver;
    /** The angles of the joints that keep the transfer's world rotation ({@link EditReach}); null: none. */
    private final WorldHeldAngles worldHeldAngles;
    /** Whether the rows are smoothed ({@link StageOutput}), which then holds the chest. */
    private final boolean smoothed;
    private final WarmStartPredictor start;
    private final FootTerms feet;
    private final PostureTerms posture;
    private final ContactTerms contacts;
    private final int[] columns;
    /** The cuts ({@link DeviationSmoothing#segments}): the smoothing does not cross them (null: no smoothing, one tree). */
    private final int[] segment;
    /** Whether a cut restarts the solve (across rigs). */
    private final boolean restartsAtCuts;
    private final double[] turn;
    private final ForwardKinematics sourceFk;
    private final ForwardKinematics targetFk;
    private final int channels;
    private final StageOutput rows;
    private final double[] out;

    private final double[] theta0;
    private final double[] row;
    private final double[] transferRow;
    private final double[] solvedPrevious;
    private final double[] basePositions;
    private double[] sourceRow;
    private double[] previousSourceRow;
    private double[] guideRow;
    private double[] previousGuideRow;
    private double[] x;
    private double[] previousX;

    /**
     * @param dgp the instance from {@code source}'s skeleton to {@code target} along {@code map}, with the
     *     paper's unbounded horizon of the interaction distance: the floors' and the figures' (the solve
     *     looks {@link DgpSettings#interactionHorizonSeconds} ahead)
     * @param base the transfer: pinned joints, the proximal centre, feet and position channels
     * @param guide the angles a restart starts from and whose change the warm start follows
     *     (the transfer, or stage K − 1's output for the last stage of {@link StageChain#GUIDED})
     * @param helper the thread the output is smoothed on while the frames are solved (null: the caller's)
     * @param figures fed the run's figures as the output is floored (null: none; {@link StageOutput})
     * @param sourceUp the source's up axis; across rigs the source positions are turned into the
     *     character's world ({@link PoseTransfer#upRotation}) before they make the instance
     */
    StageLoop(DgpSettings settings, SpgOptions spg, Motion source, Skeleton target, DynDgp dgp, Motion base,
            Motion guide, Correspondence map, int sourceUp, int targetUp, FrameLog log, Executor helper,
            RunFigures figures) {
        this.source = source;
        this.target = target;
        this.dgp = dgp;
        this.solveInstance = dgp.withInteractionHorizon(settings.interactionHorizonFrames(source.frameTimeSeconds()));
        this.base = base;
        this.guide = guide;
        this.log = log;
        boolean acrossRigs = !map.isIdentity();
        boolean reach = !acrossRigs && settings.editReach();
        int bodyRoot = acrossRigs ? 0 : RootTranslation.translatedJoint(source);
        boolean[] held = reach ? EditReach.heldJoints(source.skeleton(), target, bodyRoot) : null;
        boolean[] worldHeld = reach ? EditReach.worldHeldJoints(source.skeleton(), target, bodyRoot) : null;
        // the joints above the body's root only place the clip: held whatever the edit's reach
        boolean[] pinned = reach ? held : EditReach.aboveBody(target, bodyRoot);
        this.solver = new FrameSolver(settings, spg, target, dgp.targetVertices(), acrossRigs, pinned, worldHeld);
        // h_t of the source's hands: where the transfer keeps the contacts (a trunk edit) the chest
        // keeps them too; the clip floor spends its slack on the touching frames (it asks for the
        // pairs only when it floors the clip)
        boolean contactsOn = reach && settings.contactWeight() > 0;
        Supplier<ContactHold.ContactFrames> contactFrames = contactsOn
                ? () -> ContactHold.frames(source, ContactTerms.parts(target), dgp.delta()) : null;
        ContactHold.ContactFrames contact = contactsOn
                && ContactHold.chestJoints(source.skeleton(), target, held, worldHeld) != null ? contactFrames.get() : null;
        ContactHold hold = contact != null ? ContactHold.of(source.skeleton(), target, held, worldHeld, contact) : null;
        this.worldHeldAngles = reach ? WorldHeldAngles.of(target, worldHeld, hold) : null;
        this.columns = solver.columns();
        // the output's rows only (StageOutput): the next frame's solve starts from its own angles
        TwistToTransfer twist = settings.twistToTransfer() && !acrossRigs
                ? TwistToTransfer.of(target, columns, FrameSolver.pinnedVariables(target, columns, dgp.targetVertices(), pinned))
                : null;
        this.start = new WarmStartPredictor(settings.warmStart(), columns);
        double footWeight = settings.footWeight(dgp.anchorWeight());
        this.feet = footWeight > 0 ? FootTerms.along(PlantedFeet.of(source, sourceUp), map, footWeight) : null;
        // on one tree only: across rigs the transfer is a pose transfer, and the proximal term holds its angles
        double postureWeight = acrossRigs ? 0 : settings.postureWeight() * dgp.balancedAnchorWeight();
        this.posture = postureWeight > 0
                ? PostureTerms.of(target, dgp.targetVertices(), postureWeight, held != null ? PostureTerms.TRUNK_FACTOR : 1)
                : null;
        // on one tree only (the pairs' source vertices are the target's)
        this.contacts = !acrossRigs && settings.contactWeight() > 0
                ? ContactTerms.of(solveInstance, target, settings.contactWeight(), source, held) : null;
        this.turn = acrossRigs && sourceUp != targetUp ? PoseTransfer.upRotation(sourceUp, targetUp) : null;
        this.restartsAtCuts = acrossRigs;
        this.segment = restartsAtCuts || settings.smoothingFrames() > 0 ? DeviationSmoothing.segments(base) : null;
        this.sourceFk = new ForwardKinematics(source.skeleton());
        this.targetFk = new ForwardKinematics(target);
        this.channels = target.channelCount();
        // the clip floor's own solves, over the joints this stage frees
        PostureTerms towardTransfer = posture;
        boolean pairs = contacts != null;
        SpgOptions improvedStop = spg.withStepDecreaseTolerance(FloorSolves.IMPROVED_STOP_FACTOR * spg.stepDecreaseTolerance());
        Supplier<FloorSolves> solves = acrossRigs ? null
                : () -> new FloorSolves(new FrameSolver(settings, spg, target, dgp.targetVertices(), false, pinned, worldHeld),
                        new FrameSolver(settings, improvedStop, target, dgp.targetVertices(), false, pinned, worldHeld),
                        new FrameSolver(settings, improvedStop, target, dgp.targetVertices(), false, pinned, worldHeld),
                        solveInstance, towardTransfer,
                        pairs ? ContactTerms.of(solveInstance, target, settings.contactWeight(), source, held) : null,
                        pairs ? ContactTerms.of(solveInstance, target, settings.contactWeight(), source, held) : null, log);
        // the touching runs' solves, one per stop (ClipFloor.solvedOnRuns)
        Supplier<List<FloorSolves>> runSolves = acrossRigs || !pairs ? null
                : () -> touchingRunSolves = ClipFloor.RUN_STOP_FACTORS.stream().map(factor -> new FloorSolves(
                        new FrameSolver(settings, spg.withStepDecreaseTolerance(factor * spg.stepDecreaseTolerance()),
                                target, dgp.targetVertices(), false, pinned, worldHeld), null, null, solveInstance,
                        towardTransfer, ContactTerms.of(solveInstance, target, settings.contactWeight(), source, held),
                        null, log)).toList();
        this.rows = new StageOutput(target, source, base, dgp, settings.smoothingFrames(), segment, helper, figures,
                settings.clipFloor() && !acrossRigs, turn, twist, reach ? WorldHeldAngles.of(target, worldHeld, hold) : null,
                contact != null ? () -> contact : contactFrames, solves, runSolves);
        this.smoothed = rows.smooths();
        this.out = rows.rows();
        this.theta0 = new double[columns.length];
        this.row = new double[channels];
        this.transferRow = new double[channels];
        this.sourceRow = new double[source.skeleton().channelCount()];
        this.previousSourceRow = new double[sourceRow.length];
        this.guideRow = new double[channels];
        this.previousGuideRow = new double[channels];
        this.x = new double[3 * source.skeleton().vertexCount()];
        this.previousX = new double[x.length];
        this.solvedPrevious = new double[3 * target.vertexCount()];
        this.basePositions = new double[solvedPrevious.length];
    }

    /** Solves frame {@code t}; frames come in order 0, 1, 2, …. */
    void frame(int t) {
        source.copyFrame(t, sourceRow);
        base.copyFrame(t, transferRow);
        System.arraycopy(transferRow, 0, row, 0, channels);
        guide.copyFrame(t, guideRow);
        System.arraycopy(sourceFk.compute(sourceRow).positions(), 0, x, 0, x.length);
        PoseTransfer.turn(turn, x);
        // on one tree the transfer's rotations are the source's: its positions then need no trigonometry
        System.arraycopy(targetFk.computeWithRotationsOf(transferRow, sourceFk, sourceRow).positions(), 0, basePositions, 0,
                basePositions.length);
        boolean restart = t == 0 || (restartsAtCuts && segment[t] != segment[t - 1]);
        FrameInstance terms;
        if (restart) {
            start.restart(guideRow, theta0);
            solver.resetSpectralStep();
            terms = solveInstance.firstFrame(x);
        } else {
            start.predict(guideRow, previousGuideRow, theta0);
            terms = solveInstance.nextFrame(previousX, x, solvedPrevious, basePositions);
        }
        // the floor's terms of frame t > 0 are those from frames t − 1 and t, which a cut's restart does not build;
        // they are the paper's pairs (the floor keeps the residual at most the transfer's on the paper's
        // instance), the solve's only where the horizons agree: else the floor takes them on the
        // smoothing's thread (null: TransferFloor sums them itself)
        FrameInstance floorTerms = restart && t > 0 || solveInstance != dgp ? null : terms;
        if (contacts != null) {
            terms = contacts.applyTo(terms, t);
        }
        if (feet != null) {
            terms = feet.addTo(terms, t, basePositions);
        }
        if (posture != null) {
            terms = posture.addTo(terms, basePositions);
        }
        solver.prepare(transferRow, theta0);
        boolean repeated = t > 0 && Arrays.equals(sourceRow, previousSourceRow);
        if (repeated) {
            log.repeated(t, log.stress(t - 1));
            write(start.previous());
        } else {
            FrameSolver.Solution s = solver.solve(t, terms, transferRow, basePositions, theta0, restart);
            log.solved(t, s.stress(), s.iterations(), s.evaluations(), s.stopReason());
            double[] theta = s.theta();
            nextToTransfer(theta);
            write(theta);
            if (worldHeldAngles != null) {
                worldHeldAngles.writeTops(row, transferRow);
                read(theta);
            }
            start.solved(theta, guideRow, restart);
            // targetFk holds the transfer's frame, which row differs from only in the free variables
            // and the world-held joints' angles
            System.arraycopy(targetFk.computeChanged(row, transferRow).positions(), 0, solvedPrevious, 0,
                    solvedPrevious.length);
        }
        if (worldHeldAngles != null && !smoothed) {
            // the chest held near contacts: in the output only, the next frame's solve starts from the
            // row as solved (with the smoothing, the smoothed row is held: StageOutput)
            worldHeldAngles.solved(row, transferRow, t);
        }
        System.arraycopy(row, 0, out, t * channels, channels);
        rows.solved(t, x, basePositions, floorTerms);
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

    /**
     * Each angle as the same rotation next to the transfer's angle (no drift by 2π). A method of its
     * own, as {@link #write}: {@link #frame} has no loop, so a cold run compiles no copy of it on the
     * stack.
     */
    private void nextToTransfer(double[] theta) {
        for (int j = 0; j < columns.length; j++) {
            double reference = transferRow[columns[j]];
            theta[j] = reference + Angles.wrap(theta[j] - reference);
        }
    }

    private void write(double[] theta) {
        for (int j = 0; j < columns.length; j++) {
            row[columns[j]] = theta[j];
        }
    }

    private void read(double[] theta) {
        for (int j = 0; j < columns.length; j++) {
            theta[j] = row[columns[j]];
        }
    }

    /**
     * The stage's output ({@link StageOutput}): its correction over the transfer
     * {@link DeviationSmoothing smoothed}, no frame's intra-frame error lifted above the transfer's
     * where the solve kept it below ({@link TransferFloor}); the frames the touching runs' solves
     * re-solved added to the log ({@link FrameLog#touchingRunResolves}).
     */
    Motion output() {
        Motion output = rows.output();
        if (touchingRunSolves != null) {
            for (int stop = 0; stop < touchingRunSolves.size(); stop++) {
                log.touchingRunResolved(stop, touchingRunSolves.get(stop).resolvedFrames());
            }
        }
        return output;
    }

    /** Whether {@link #output()} moved frames by the clip floor ({@link ClipFloor}). */
    boolean clipFloored() {
        return rows.clipFloored();
    }
}
