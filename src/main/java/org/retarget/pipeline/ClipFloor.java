package org.retarget.pipeline;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.function.Supplier;
import org.retarget.dgp.DynDgp;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Motion;

/**
 * A clip is never worse than the angle transfer ({@link DgpSettings#clipFloor()}; not in the
 * paper): where the clip's intra-frame error Σ_t Σ π (‖x_a − x_b‖ − δ)² is above the transfer's —
 * its residual is — every frame whose error is above the transfer frame's is moved toward a target
 * pose, each joint's rotation along the geodesic to the target's
 * ({@link DeviationSmoothing#scaleDeviation}), by a fraction that changes smoothly over time:
 * <ul>
 * <li>with {@link FloorSolves} (and no joint world-held), the rows near contact first re-solved
 *     ({@link FloorSolves#resolved}), each moved along the geodesic to its re-solved row by n_t, the
 *     spread (as below) of whether the source has a contact pair touching (within Δ);</li>
 * <li>the target: the transfer's frame, or with {@link FloorSolves} (and no joint world-held) the
 *     transfer's frame improved on the paper's distances ({@link FloorSolves#improved}), its deviation
 *     from the transfer's scaled by 1 − n_t (near contact the transfer's distances, not the paper's
 *     δ that asks the hands apart), halved until the frame's error is at most the transfer's;</li>
 * <li>α_t, a fraction that brings frame t to at most the transfer's error, found by bisection from
 *     the solved frame (0 for a frame already there; the error need not be monotone along the way);</li>
 * <li>ᾱ, the maximum of α over ±{@value #WINDOW} frames blurred by a Gaussian of σ = {@value #WINDOW}/2
 *     frames, so the move ramps in and out instead of jumping;</li>
 * <li>frame t moved by a_t = max(α_t, ᾱ_t), or, where that pose is above the transfer's error (the
 *     error is not monotone along the way), by the fraction nearest a_t that is not: the largest
 *     between α_t and a_t, or the smallest between a_t and 1 where that is nearer (the full move is
 *     the target, at most the transfer's error), so the move keeps to its ramp where it can;</li>
 * <li>the runs of frames so cut short of their ramp (a step in the fractions: a one-frame pop where
 *     the error humps above the transfer's along the way) moved by a_t after all, cheapest first,
 *     where the clip's error stays at most the transfer's ({@link #keepRamps}).</li>
 * </ul>
 * So no frame ends above the transfer frame's error but those of a ramp kept (to the rounding of a
 * full move, whose rotations come back through Euler angles). Where the source's hands touch (a pair of
 * {@link ContactHold.ContactFrames} within Δ), the moves undo the contacts the solve kept, and the
 * frames whose error is below the transfer's leave the clip slack: the frames then move by
 * (a_t + G_t (1 − a_t)) (1 − P_t) instead, toward the target moved G_t of the way to the row that keeps
 * the contacts ({@link FloorSolves#kept}: the improved frame with the contact pairs, its deviation from
 * the transfer's smoothed over σ = {@value #KEPT_SMOOTHING} frames; with {@link FloorSolves}, near
 * contact, where the frame may move): P (back toward the solved row) and G (toward the contacts
 * kept), as {@link #protection} spends the slack on the touching frames whose hands' contact pairs
 * (the wrists, each fingertip with the head top) gain the most per error — frames near them may then
 * end above the transfer frame's error, the clip's total Σ_t not: the clip's residual is at most the
 * transfer's. A clip already at most the
 * transfer's is left as it is: frames above the transfer within a clip below it stay, as moving them
 * would jump where the clip needs no floor (docs/quality.md). The world-held joints ({@link EditReach})
 * are not moved along their own geodesic: at every fraction their angles are derived again from the
 * transfer's world rotations ({@link WorldHeldAngles}).
 */
final class ClipFloor {
    /** The half-width, in frames, of the envelope of the fractions. */
    static final int WINDOW = 4;
    /** Halvings of every bisection (to 1/256 of the way). */
    private static final int HALVINGS = 8;
    /** Levels of the protection of a run of touching frames ({@link #protection}): 1/16, 2/16, …, 1. */
    private static final int LEVELS = 16;
    /** How far, in frames, a change of one frame's fraction reaches through {@link #blurredMaximum(double[])}: ±W, then ±⌈3σ⌉. */
    private static final int REACH = WINDOW + (int) Math.ceil(3 * (WINDOW / 2.0));
    /**
     * Below this fraction no improved target is solved: where the frame's move (at most the spread of
     * the frames above the transfer's) or the target's kept deviation 1 − n_t is below it.
     */
    static final double LEAST_MOVE = 0.05;
    /** σ in frames of the smoothing of the rows that keep the contacts (their deviation from the transfer's, {@link #keptRows}). */
    static final double KEPT_SMOOTHING = 3;
    /**
     * The stops of the touching runs' solves ({@link #solvedOnRuns}), as multiples of the stage's
     * step-decrease tolerance, loosest first: a run is solved at each in turn while the looser ones
     * kept every frame within both errors, and keeps the best.
     */
    static final List<Double> RUN_STOP_FACTORS = List.of(0.1, 0.01);
    /**
     * A touching run whose hands' contact error is at most this share of the transfer rows' keeps
     * its rows without a solve ({@link #solvedOnRuns}).
     */
    static final double RUN_SHARE = 0.125;
    /**
     * Nor a run whose hands' contact error is at most this many Δ above that per frame with an error
     * (the benchmark's 0.01 % of height).
     */
    static final double LEAST_RUN_ERROR = 0.001;
    /** The least contact error, in Δ, a raise of the protection must lower (no raise for rounding). */
    private static final double LEAST_GAIN = 1e-6;

    private final Motion transfer;
    private final DynDgp dgp;
    private final int channels;
    private final ForwardKinematics outFk;
    private final ForwardKinematics transferFk;
    private final double[] transferRow;
    /** The transfer's positions of each frame, computed when first needed. */
    private final double[][] transferPositions;
    private final double[] from;
    private final double[] to;
    private final double[] moved;
    private final double[] sums = new double[3];
    private final DynDgp.PairBuffers pairBuffers;
    /** The rows the frames move toward, set once before the fractions: null the transfer's, else {@link #improvedTargets}. */
    private double[] targetRows;
    /** Per frame the row that keeps the contacts ({@link FloorSolves#kept}; null: none), set with {@link #targetRows}. */
    private double[][] keptRows;
    /** Frame {@link #frame}'s row of {@link #keptRows} (null: none). */
    private double[] kept;
    private final double[] toKept;
    private double[] previous;
    private double[] x;
    private double[] z;
    private double transferError;
    /** The frame {@link #frame} set. */
    private int frame;
    /** Null: no world-held joint. */
    private final WorldHeldAngles worldHeld;

    private ClipFloor(Motion transfer, DynDgp dgp, WorldHeldAngles worldHeld) {
        this.worldHeld = worldHeld;
        this.transfer = transfer;
        this.dgp = dgp;
        this.pairBuffers = dgp.pairBuffers();
        this.channels = transfer.skeleton().channelCount();
        this.outFk = new ForwardKinematics(transfer.skeleton());
        this.transferFk = new ForwardKinematics(transfer.skeleton());
        this.transferRow = new double[channels];
        this.transferPositions = new double[transfer.frameCount()][];
        this.from = new double[channels];
        this.to = new double[channels];
        this.moved = new double[channels];
        this.toKept = new double[channels];
    }

    /**
     * Applies the floor in place to {@code out} (rows of the target) against {@code transfer}, with
     * the source and the stage's instance {@code dgp}; {@code turn} turns the source positions into
     * the target's world (null: none); {@code worldHeld} derives the world-held joints' angles (null:
     * none); {@code contactFrames} gives the source's contact pairs ({@link ContactHold#frames}; null:
     * none; asked for only when the clip is above the transfer's); {@code solves} re-solves the rows
     * near contact and improves the transfer's frames into the targets (null, or with world-held
     * joints: neither; asked for only when the clip is above the transfer's).
     * Returns how many frames moved (0 when the clip is at most the transfer's).
     */
    static int apply(double[] out, Motion transfer, Motion source, DynDgp dgp, double[] turn,
            WorldHeldAngles worldHeld, Supplier<ContactHold.ContactFrames> contactFrames, Supplier<FloorSolves> floorSolves) {
        int frames = source.frameCount();
        double[][] sourcePositions = sourcePositions(source, turn);
        ClipFloor floor = new ClipFloor(transfer, dgp, worldHeld);
        double clipError = 0;
        double clipTransferError = 0;
        double[] error = new double[frames];
        double[] limit = new double[frames];
        for (int t = 0; t < frames; t++) {
            floor.frame(t, sourcePositions, out);
            error[t] = floor.errorAt(0);
            limit[t] = floor.transferError;
            clipError += error[t];
            clipTransferError += limit[t];
        }
        if (clipError <= clipTransferError) {
            return 0;
        }
        ContactHold.ContactFrames contact = contactFrames != null ? contactFrames.get() : null;
        ContactHold.NearContact near = contact != null ? contact.nearContact(source)
                : new ContactHold.NearContact(new boolean[frames], new double[frames]);
        boolean[] touching = near.touching();
        if (floorSolves != null && worldHeld == null) {
            FloorSolves solves = floorSolves.get();
            double[] spread = near.spread();
            if (contact != null && solves.hasContacts()) {
                clipError = floor.resolve(new BlendedResolve(transfer.skeleton(), () -> solves, spread), error,
                        sourcePositions, out);
            }
            double[] above = new double[frames];
            for (int t = 0; t < frames; t++) {
                above[t] = error[t] > limit[t] ? 1 : 0;
            }
            // a_t is at most the spread of the frames above the transfer's
            double[] reach = blurredMaximum(above);
            floor.targetRows = floor.improvedTargets(solves, spread, reach, sourcePositions, out);
            if (contact != null && solves.hasContacts()) {
                floor.keptRows = floor.keptRows(solves, spread, sourcePositions, out);
            }
        }
        double[] alpha = new double[frames];
        for (int t = 0; t < frames; t++) {
            if (error[t] > limit[t]) {
                floor.frame(t, sourcePositions, out);
                alpha[t] = floor.boundary(0, 1, false);
            }
        }
        double[] envelope = blurredMaximum(alpha);
        double[] ramp = new double[frames];
        double[] move = new double[frames];
        boolean touchingMoves = false;
        boolean cut = false;
        for (int t = 0; t < frames; t++) {
            double a = Math.min(1, Math.max(alpha[t], envelope[t]));
            if (a <= 0) {
                continue;
            }
            ramp[t] = a;
            floor.frame(t, sourcePositions, out);
            if (a > alpha[t] && floor.errorAt(a) > floor.transferError) {
                a = floor.nearestAtMost(alpha[t], a);
                cut = true;
            }
            move[t] = a;
            error[t] = floor.errorAt(a);
            touchingMoves |= touching[t];
        }
        double[][] protection = touchingMoves
                ? floor.protection(move, touching, error, clipTransferError, contact, sourcePositions, out)
                : new double[][] {new double[frames], new double[frames]};
        if (cut) {
            // the moves the frames end with: a_t, or the ramp where it is kept
            move = floor.keepRamps(ramp, move, protection, clipTransferError, sourcePositions, out);
        }
        int count = 0;
        for (int t = 0; t < frames; t++) {
            floor.frame(t, sourcePositions, out);
            if (floor.fraction(move[t], protection[0][t], protection[1][t]) <= 0) {
                continue;
            }
            floor.errorAt(move[t], protection[0][t], protection[1][t]);
            System.arraycopy(floor.moved, 0, out, t * floor.channels, floor.channels);
            count++;
        }
        return count;
    }

    /** The source's positions of every frame, turned by {@code turn} into the target's world (null: none). */
    private static double[][] sourcePositions(Motion source, double[] turn) {
        ForwardKinematics sourceFk = new ForwardKinematics(source.skeleton());
        double[] sourceRow = new double[source.skeleton().channelCount()];
        double[][] positions = new double[source.frameCount()][];
        for (int t = 0; t < positions.length; t++) {
            positions[t] = sourceFk.compute(source.copyFrame(t, sourceRow)).positions().clone();
            PoseTransfer.turn(turn, positions[t]);
        }
        return positions;
    }

    /**
     * The touching runs solved on (not in the paper), for a clip at most the transfer's error: each
     * maximal run of frames with n_t &gt; 0 ({@code spread}: {@link ContactHold.NearContact#spread} of
     * the source's contact pairs {@code contact}) whose hands' contact error Σ_t E_t
     * ({@link ContactHold.ContactFrames#error}) is above {@value #RUN_SHARE} of the transfer rows'
     * (and {@value #LEAST_RUN_ERROR} Δ a frame) is re-solved and blended in ({@link BlendedResolve})
     * by {@code solves} in turn, their stops tighter than the stage's ({@link #RUN_STOP_FACTORS},
     * loosest first: the descent the stage's stop cut short, which leaves a hand trailing its target
     * over an approach), so that the run's ends blend into the rows around it. Of the re-solved runs
     * where no frame's error Σ π (d − δ)² ends above both its own and the transfer frame's and the
     * clip's stays at most the transfer's, the one of the lowest Σ_t E_t is kept if lower than the
     * run's; else the run keeps its rows (where the converged solve has the hands further off). A
     * re-solve stops at its first frame above both errors, and the tighter stops are then not solved
     * on the run; on the last run solved on, it also stops where its Σ_t E_t reaches the best one's
     * (on an earlier run it goes on: each solve's spectral step carries on to its next run).
     * {@code out} changed in place; returns how many frames moved.
     */
    static int solvedOnRuns(double[] out, Motion transfer, Motion source, DynDgp dgp, double[] turn,
            ContactHold.ContactFrames contact, double[] spread, List<FloorSolves> solves) {
        int frames = source.frameCount();
        double[][] sourcePositions = sourcePositions(source, turn);
        List<BlendedResolve> resolves = solves.stream()
                .map(solve -> new BlendedResolve(transfer.skeleton(), () -> solve, spread)).toList();
        ClipFloor floor = new ClipFloor(transfer, dgp, null);
        double[] error = new double[frames];
        double[] limit = new double[frames];
        double slack = 0;
        for (int t = 0; t < frames; t++) {
            floor.frame(t, sourcePositions, out);
            error[t] = floor.errorAt(0);
            limit[t] = floor.transferError;
            slack += limit[t] - error[t];
        }
        // the runs to solve on, known before any solve: the output of one run changes no other's rows
        List<int[]> runs = new ArrayList<>();
        List<Double> runErrors = new ArrayList<>();
        for (int t = 0; t < frames; t++) {
            if (spread[t] <= 0) {
                continue;
            }
            int first = t;
            while (t + 1 < frames && spread[t + 1] > 0) {
                t++;
            }
            double before = 0;
            double transferred = 0;
            int counted = 0;
            for (int s = first; s <= t; s++) {
                floor.frame(s, sourcePositions, out);
                double e = contact.error(floor.x, floor.outFk.compute(floor.from).positions());
                before += e;
                counted += e > 0 ? 1 : 0;
                transferred += contact.error(floor.x, floor.z);
            }
            if (before > RUN_SHARE * transferred + LEAST_RUN_ERROR * contact.delta() * counted) {
                runs.add(new int[] {first, t});
                runErrors.add(before);
            }
        }
        int channels = floor.channels;
        double[] run = new double[out.length];
        double[] best = new double[out.length];
        int count = 0;
        int next = 0;
        for (int r = 0; r < runs.size(); r++) {
            int first = runs.get(r)[0];
            int last = runs.get(r)[1];
            for (; next < first; next++) {
                for (BlendedResolve resolve : resolves) {
                    resolve.skip(next);
                }
            }
            next = last + 1;
            double before = runErrors.get(r);
            // each solve's spectral step carries on to its next run: only on the last run may a solve
            // stop where its contact error, which only grows, reaches the best one's
            boolean lastRun = r == runs.size() - 1;
            double bestError = before;
            double bestAdded = 0;
            // a tighter stop is solved on the run only where every looser one kept each frame within both errors
            boolean looserWithin = true;
            for (BlendedResolve resolve : resolves) {
                if (!looserWithin) {
                    for (int s = first; s <= last; s++) {
                        resolve.skip(s);
                    }
                    continue;
                }
                resolve.follows(first == 0 ? null : Arrays.copyOfRange(out, (first - 1) * channels, first * channels));
                double after = 0;
                double added = 0;
                boolean within = true;
                for (int s = first; s <= last; s++) {
                    if (!within || lastRun && after >= bestError) {
                        // a frame above both its own and the transfer frame's error, or hands no better: the run keeps its rows
                        resolve.skip(s);
                        continue;
                    }
                    floor.frame(s, sourcePositions, out);
                    double[] moved = resolve.moved(s, floor.previous, floor.x, floor.from, floor.transferRow, floor.z);
                    double e = floor.rowError(moved);
                    after += contact.error(floor.x, floor.outFk.positions());
                    resolve.follows(moved);
                    within &= e <= Math.max(error[s], limit[s]);
                    added += e - error[s];
                    System.arraycopy(moved, 0, run, s * channels, channels);
                }
                looserWithin = within;
                if (within && after < bestError && added <= slack) {
                    bestError = after;
                    bestAdded = added;
                    System.arraycopy(run, first * channels, best, first * channels, (last - first + 1) * channels);
                }
            }
            if (bestError < before) {
                System.arraycopy(best, first * channels, out, first * channels, (last - first + 1) * channels);
                slack -= bestAdded;
                count += last - first + 1;
            }
        }
        for (; next < frames; next++) {
            for (BlendedResolve resolve : resolves) {
                resolve.skip(next);
            }
        }
        return count;
    }

    /**
     * The rows near contact ({@link BlendedResolve#near}) re-solved and blended in by {@code resolve},
     * in order; {@code error} updated. Returns the clip's error.
     */
    private double resolve(BlendedResolve resolve, double[] error, double[][] sourcePositions, double[] out) {
        int frames = error.length;
        double clip = 0;
        for (int t = 0; t < frames; t++) {
            frame(t, sourcePositions, out);
            if (resolve.near(t)) {
                System.arraycopy(resolve.moved(t, previous, x, from, transferRow, z), 0, out, t * channels, channels);
                frame(t, sourcePositions, out);
                error[t] = errorAt(0);
            } else {
                resolve.skip(t);
            }
            clip += error[t];
            resolve.follows(from);
        }
        return clip;
    }

    /**
     * The targets of the frames that may move by {@value #LEAST_MOVE} or more (where the spread of the
     * frames above the transfer's {@code limit} is): {@link FloorSolves#improved}, its deviation from the
     * transfer's scaled by 1 − n_t (n = {@code spread}, as in {@link #resolve}) and halved (at most
     * {@value #HALVINGS} times, then the transfer's) until the frame's error is at most the transfer's;
     * the transfer's where 1 − n_t is below {@value #LEAST_MOVE} (no solve). Returns the rows of all
     * frames, the transfer's elsewhere.
     */
    private double[] improvedTargets(FloorSolves solves, double[] spread, double[] reach, double[][] sourcePositions,
            double[] out) {
        int frames = spread.length;
        double[] rows = transfer.values();
        double[] row = new double[channels];
        double[] target = new double[channels];
        for (int t = 0; t < frames; t++) {
            double keep = 1 - spread[t];
            if (reach[t] < LEAST_MOVE || keep < LEAST_MOVE) {
                continue;
            }
            frame(t, sourcePositions, out);
            System.arraycopy(transferRow, 0, row, 0, channels);
            double[] improved = solves.improved(t, previous, x, row, z);
            for (int k = 0; keep > 0; k++) {
                DeviationSmoothing.scaleDeviation(transfer.skeleton(), improved, row, keep, target);
                if (rowError(target) <= transferError) {
                    break;
                }
                keep = k < HALVINGS ? keep / 2 : 0;
            }
            if (keep > 0) {
                System.arraycopy(target, 0, rows, t * channels, channels);
            }
        }
        return rows;
    }

    /**
     * The rows that keep the contacts ({@link FloorSolves#kept}) of the frames near contact
     * ({@code spread} above 0: every frame G may reach, so G moves no frame by a step), their deviation
     * from the transfer's smoothed over σ = {@value #KEPT_SMOOTHING} frames with the targets' rows
     * ({@link #improvedTargets}) between them; null elsewhere.
     */
    private double[][] keptRows(FloorSolves solves, double[] spread, double[][] sourcePositions,
            double[] out) {
        int frames = spread.length;
        double[][] rows = new double[frames][];
        for (int t = 0; t < frames; t++) {
            if (spread[t] > 0) {
                frame(t, sourcePositions, out);
                rows[t] = solves.kept(t, previous, x, transferRow.clone(), z);
            } else {
                solves.skipKept(t);
            }
        }
        // each frame's solve stops somewhere in a flat valley: smooth their deviation from the transfer's
        // (the targets' rows between them), as the solve's own rows are
        double[] all = targetRows.clone();
        for (int t = 0; t < frames; t++) {
            if (rows[t] != null) {
                System.arraycopy(rows[t], 0, all, t * channels, channels);
            }
        }
        DeviationSmoothing.smoothInPlace(all, transfer, KEPT_SMOOTHING);
        for (int t = 0; t < frames; t++) {
            if (rows[t] != null) {
                System.arraycopy(all, t * channels, rows[t], 0, channels);
            }
        }
        return rows;
    }

    /**
     * The protection P and the contact keeping G of each frame ({@link #fraction}): each the spread
     * ({@link #blurredMaximum(double[])}, as the fractions are) of a level that is q_s (for P; g_s for
     * G) on the frames of run s (a maximal run of touching frames that move, a_t &gt; 0) and 0
     * elsewhere. From q = g = 0, greedily: of every run's raise of q to a higher level (1/{@value #LEVELS},
     * 2/{@value #LEVELS}, …, 1) that keeps the clip at most the transfer's ({@code budget}), the one that
     * lowers the hands' contact error Σ_t E_t (E_t = {@link ContactHold.ContactFrames#error}) the most per
     * error it adds, until no raise lowers it; then, with rows that keep the contacts, so on with the
     * raises of q and of g. With rows that keep the contacts the greedy also runs raising q or g from
     * q = g = 0, and the allocation of the lower Σ_t E_t is kept (the protection first spends the slack
     * on moving frames back to their solved rows before any g is raised; from the start, a run whose
     * kept rows cost much may end worse, docs/quality.md). {@code error} holds each frame's error at
     * a_t ({@code move}). Returns {P, G}.
     */
    private double[][] protection(double[] move, boolean[] touching, double[] error, double budget,
            ContactHold.ContactFrames contact, double[][] sourcePositions, double[] out) {
        int frames = move.length;
        List<int[]> runs = new ArrayList<>();
        for (int t = 0; t < frames; t++) {
            if (move[t] > 0 && touching[t]) {
                int first = t;
                while (t + 1 < frames && move[t + 1] > 0 && touching[t + 1]) {
                    t++;
                }
                runs.add(new int[] {first, t});
            }
        }
        int[][] level = new int[2][runs.size()];
        Protection first = new Protection(move, error.clone(), touching, contact, sourcePositions, out);
        raiseGreedily(first, runs, level, 1, budget);
        if (keptRows == null) {
            return first.spread;
        }
        raiseGreedily(first, runs, level, 2, budget);
        Protection both = new Protection(move, error.clone(), touching, contact, sourcePositions, out);
        raiseGreedily(both, runs, new int[2][runs.size()], 2, budget);
        return both.contactError() < first.contactError() ? both.spread : first.spread;
    }

    /**
     * Raises the levels of {@code runs}' first {@code kinds} kinds (q; q and g) in {@code state},
     * greedily ({@link #protection}), from {@code level}; {@code level} updated.
     */
    private void raiseGreedily(Protection state, List<int[]> runs, int[][] level, int kinds, double budget) {
        // per run its best raise of either kind (null: none), computed again near a change
        Raise[] raise = new Raise[runs.size()];
        boolean[] stale = new boolean[runs.size()];
        Arrays.fill(stale, true);
        while (true) {
            int best = -1;
            for (int r = 0; r < runs.size(); r++) {
                if (stale[r]) {
                    raise[r] = null;
                    for (int kind = 0; kind < kinds; kind++) {
                        Raise candidate = state.bestRaise(runs.get(r), kind, level[kind][r], budget);
                        if (candidate != null && (raise[r] == null || candidate.gain() > raise[r].gain())) {
                            raise[r] = candidate;
                        }
                    }
                    stale[r] = false;
                }
                if (raise[r] != null && (best < 0 || raise[r].gain() > raise[best].gain())) {
                    best = r;
                }
            }
            if (best < 0) {
                break;
            }
            int[] run = runs.get(best);
            level[raise[best].kind()][best] = raise[best].level();
            state.raise(run, raise[best].kind(), raise[best].level());
            for (int r = 0; r < runs.size(); r++) {
                int[] other = runs.get(r);
                boolean overlaps = other[0] - REACH <= run[1] + REACH && other[1] + REACH >= run[0] - REACH;
                // a raise elsewhere may no longer fit the budget
                stale[r] |= overlaps || raise[r] != null && state.clip + raise[r].error() > budget;
            }
        }
    }

    /**
     * The runs of frames whose move was cut short of the ramp a_t ({@code ramp} ≠ {@code move}: a
     * step in the fractions, so a one-frame pop) moved by the ramp after all ({@link #fraction} with
     * {@code protection} = {P, G}): the runs that add the least error first, each where the clip's
     * error stays at most the transfer's ({@code budget}) — their frames end a little above the
     * transfer frame's error, the clip not. Returns the moves, {@code move} with the ramps kept.
     */
    private double[] keepRamps(double[] ramp, double[] move, double[][] protection, double budget,
            double[][] sourcePositions, double[] out) {
        int frames = move.length;
        double[] moves = move.clone();
        double clip = 0;
        double[] error = new double[frames];
        for (int t = 0; t < frames; t++) {
            frame(t, sourcePositions, out);
            error[t] = errorAt(move[t], protection[0][t], protection[1][t]);
            clip += error[t];
        }
        List<double[]> runs = new ArrayList<>();
        for (int t = 0; t < frames; t++) {
            if (ramp[t] != move[t]) {
                int first = t;
                double added = 0;
                for (; t < frames && ramp[t] != move[t]; t++) {
                    frame(t, sourcePositions, out);
                    added += errorAt(ramp[t], protection[0][t], protection[1][t]) - error[t];
                }
                runs.add(new double[] {added, first, t});
            }
        }
        runs.sort((a, b) -> Double.compare(a[0], b[0]));
        for (double[] run : runs) {
            if (clip + run[0] > budget) {
                break;
            }
            clip += run[0];
            System.arraycopy(ramp, (int) run[1], moves, (int) run[1], (int) run[2] - (int) run[1]);
        }
        return moves;
    }

    /** A raise of a run's protection ({@code kind} 0) or contact keeping (1) to {@code level}: the error it adds and the contact error it adds (&lt; 0). */
    private record Raise(int kind, int level, double error, double contact) {
        /** The contact error it lowers per error it adds. */
        double gain() {
            return -contact / Math.max(error, Double.MIN_NORMAL);
        }
    }

    /** The protection's state: p and g, their spreads, each frame's error and contact error there, the clip's error. */
    private final class Protection {
        private final double[] move;
        private final double[] error;
        private final double[] contactError;
        private final boolean[] touching;
        private final ContactHold.ContactFrames contact;
        private final double[][] sourcePositions;
        private final double[] out;
        /** Per kind (0 protection, 1 contact keeping) the level of each frame and its spread. */
        final double[][] p;
        final double[][] spread;
        private final double[] trial;
        double clip;

        Protection(double[] move, double[] error, boolean[] touching, ContactHold.ContactFrames contact,
                double[][] sourcePositions, double[] out) {
            int frames = move.length;
            this.move = move;
            this.error = error;
            this.touching = touching;
            this.contact = contact;
            this.sourcePositions = sourcePositions;
            this.out = out;
            this.p = new double[2][frames];
            this.spread = new double[2][frames];
            this.trial = new double[frames];
            this.contactError = new double[frames];
            for (int t = 0; t < frames; t++) {
                clip += error[t];
                if (touching[t]) {
                    frame(t, sourcePositions, out);
                    errorAt(move[t]);
                    contactError[t] = contact.error(x, outFk.positions());
                }
            }
        }

        /**
         * Of the raises of {@code run}'s {@code kind} from {@code level} that keep the clip within {@code budget} and
         * lower the contact error, the one with the most {@link Raise#gain}; null where none.
         */
        Raise bestRaise(int[] run, int kind, int level, double budget) {
            int frames = move.length;
            int lo = Math.max(0, run[0] - 2 * REACH);
            int hi = Math.min(frames - 1, run[1] + 2 * REACH);
            Raise best = null;
            double[] levels = p[kind];
            double[] other = spread[1 - kind];
            for (int l = level + 1; l <= LEVELS; l++) {
                System.arraycopy(levels, lo, trial, lo, hi - lo + 1);
                Arrays.fill(trial, run[0], run[1] + 1, l / (double) LEVELS);
                double dError = 0;
                double dContact = 0;
                for (int t = Math.max(0, run[0] - REACH); t <= Math.min(frames - 1, run[1] + REACH); t++) {
                    double q = blurredMaximumAt(trial, t, WINDOW, WINDOW / 2.0);
                    if (q != spread[kind][t]) {
                        frame(t, sourcePositions, out);
                        dError += errorAt(move[t], kind == 0 ? q : other[t], kind == 1 ? q : other[t]) - error[t];
                        dContact += (touching[t] ? contact.error(x, outFk.positions()) : 0) - contactError[t];
                    }
                }
                Raise candidate = new Raise(kind, l, dError, dContact);
                if (dContact < -LEAST_GAIN * contact.delta() && clip + dError <= budget
                        && (best == null || candidate.gain() > best.gain())) {
                    best = candidate;
                }
            }
            return best;
        }

        /** Σ_t E_t, the clip's contact error. */
        double contactError() {
            double sum = 0;
            for (double e : contactError) {
                sum += e;
            }
            return sum;
        }

        /** Sets {@code kind}'s level of {@code run} to {@code level} and the frames it reaches to their new fractions. */
        void raise(int[] run, int kind, int level) {
            int frames = move.length;
            Arrays.fill(p[kind], run[0], run[1] + 1, level / (double) LEVELS);
            for (int t = Math.max(0, run[0] - REACH); t <= Math.min(frames - 1, run[1] + REACH); t++) {
                spread[kind][t] = blurredMaximumAt(p[kind], t, WINDOW, WINDOW / 2.0);
                frame(t, sourcePositions, out);
                double e = errorAt(move[t], spread[0][t], spread[1][t]);
                clip += e - error[t];
                error[t] = e;
                contactError[t] = touching[t] ? contact.error(x, outFk.positions()) : 0;
            }
        }
    }

    /** The maximum of {@code alpha} over ±{@value #WINDOW} frames, blurred by a Gaussian of σ = {@value #WINDOW}/2. */
    static double[] blurredMaximum(double[] alpha) {
        return blurredMaximum(alpha, WINDOW);
    }

    /** The maximum of {@code alpha} over ±{@code window} frames, blurred by a Gaussian of σ = window/2. */
    static double[] blurredMaximum(double[] alpha, int window) {
        return blurredMaximum(alpha, window, window / 2.0);
    }

    /**
     * The maximum of {@code alpha} over ±{@code window} frames, blurred by a Gaussian of σ =
     * {@code sigma} over ±⌈3σ⌉ frames.
     */
    static double[] blurredMaximum(double[] alpha, int window, double sigma) {
        double[] blurred = new double[alpha.length];
        for (int t = 0; t < alpha.length; t++) {
            blurred[t] = blurredMaximumAt(alpha, t, window, sigma);
        }
        return blurred;
    }

    /** {@link #blurredMaximum(double[], int, double)} at frame t alone. */
    private static double blurredMaximumAt(double[] alpha, int t, int window, double sigma) {
        int frames = alpha.length;
        int radius = (int) Math.ceil(3 * sigma);
        double sum = 0;
        double weight = 0;
        for (int s = Math.max(0, t - radius); s <= Math.min(frames - 1, t + radius); s++) {
            double envelope = 0;
            for (int u = Math.max(0, s - window); u <= Math.min(frames - 1, s + window); u++) {
                envelope = Math.max(envelope, alpha[u]);
            }
            double w = sigma > 0 ? Math.exp(-0.5 * (s - t) * (s - t) / (sigma * sigma)) : 1;
            sum += w * envelope;
            weight += w;
        }
        return sum / weight;
    }

    /** Frame t of {@code out}, of the transfer and of the targets for {@link #errorAt}. */
    private void frame(int t, double[][] sourcePositions, double[] out) {
        frame = t;
        previous = sourcePositions[Math.max(0, t - 1)];
        x = sourcePositions[t];
        transfer.copyFrame(t, transferRow);
        if (transferPositions[t] == null) {
            transferPositions[t] = transferFk.compute(transferRow).positions().clone();
        }
        z = transferPositions[t];
        System.arraycopy(out, t * channels, from, 0, channels);
        kept = keptRows != null ? keptRows[t] : null;
        if (targetRows != null) {
            System.arraycopy(targetRows, t * channels, to, 0, channels);
        } else {
            System.arraycopy(transferRow, 0, to, 0, channels);
        }
    }

    /**
     * Σ π (d − δ)² of the frame moved the fraction {@code a} toward its target, left in
     * {@link #moved}; the transfer frame's in {@link #transferError}.
     */
    private double errorAt(double a) {
        return errorAt(a, 0);
    }

    /**
     * The fraction of the way to its target of frame {@link #frame} that moves a = {@code move},
     * protected by P = {@code protect} and keeping the contacts by G = {@code keep}: (a + G(1 − a))(1 − P)
     * where it has a row that keeps the contacts ({@link #keptRows}), else a (1 − P).
     */
    private double fraction(double move, double protect, double keep) {
        return (kept != null ? move + keep * (1 - move) : move) * (1 - protect);
    }

    /**
     * Σ π (d − δ)² of frame {@link #frame} moved {@link #fraction} of the way toward its target
     * moved G = {@code keep} of the way to its row that keeps the contacts (none: the target), left
     * in {@link #moved}.
     */
    private double errorAt(double move, double protect, double keep) {
        return errorAt(fraction(move, protect, keep), kept != null ? keep : 0);
    }

    /**
     * Σ π (d − δ)² of the frame moved the fraction {@code a} toward its target moved {@code keep} of
     * the way to the row that keeps the contacts ({@link #keptRows}), left in {@link #moved}.
     */
    private double errorAt(double a, double keep) {
        double[] target = to;
        if (keep > 0) {
            DeviationSmoothing.scaleDeviation(transfer.skeleton(), kept, to, keep, toKept);
            target = toKept;
        }
        if (a == 0) {
            System.arraycopy(from, 0, moved, 0, channels);
        } else {
            DeviationSmoothing.scaleDeviation(transfer.skeleton(), from, target, 1 - a, moved);
            if (worldHeld != null) {
                worldHeld.write(moved, transferRow, frame, a);
            }
        }
        return rowError(moved);
    }

    /** Σ π (d − δ)² of {@code row} at the frame {@link #frame} set; the transfer frame's in {@link #transferError}. */
    private double rowError(double[] row) {
        dgp.pairSums(previous, x, outFk.compute(row).positions(), z, sums, pairBuffers);
        transferError = sums[2];
        return sums[1];
    }

    /**
     * Of the fractions whose error is at most the transfer's, the one {@link #boundary} finds nearest
     * {@code a} (above the transfer's): the highest between {@code alpha} and a, or the lowest between
     * a and 1 when that is nearer (the full move is the target, at most the transfer's error by
     * construction: an error above it by the rounding of the rotations' way back through Euler angles
     * does not rule it out).
     */
    private double nearestAtMost(double alpha, double a) {
        double below = boundary(alpha, a, true);
        if (a >= 1) {
            return below;
        }
        double above = boundary(a, 1, false);
        return above - a < a - below ? above : below;
    }

    /**
     * Bisection between {@code lo} and {@code hi}: {@code upward}, lo is at most the transfer's error
     * and hi above it, and the result is the highest fraction found at most it; else lo is above and
     * hi at most, and the result is the lowest found at most it.
     */
    private double boundary(double lo, double hi, boolean upward) {
        for (int k = 0; k < HALVINGS; k++) {
            double mid = 0.5 * (lo + hi);
            if ((errorAt(mid) <= transferError) == upward) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        return upward ? lo : hi;
    }
}
