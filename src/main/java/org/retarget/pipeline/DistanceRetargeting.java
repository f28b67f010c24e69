package org.retarget.pipeline;

import java.util.Arrays;
import java.util.OptionalDouble;
import java.util.function.BiFunction;
import java.util.function.IntConsumer;
import org.retarget.dgp.DynDgp;
import org.retarget.dgp.FrameInstance;
import org.retarget.dgp.Stress;
import org.retarget.skeleton.Correspondence;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;
import org.retarget.solve.SpgOptions;
import org.retarget.solve.SpgSolver;

/**
 * Distance-based retargeting (Section IV), frame by frame: for every frame t the stress σ_t of the
 * {@link DynDgp} instance is minimised over the frame's rotation channels on the target skeleton by
 * non-monotone SPG ({@link SpgSolver}), in the box [θ0 − π, θ0 + π] around the start θ0, where
 * <ul>
 * <li>frame 1 starts from the original angles (Section IV: "the very first frame");</li>
 * <li>frame t starts from θ̂_{t−1} + (θ_t − θ_{t−1}) plus half the last change of the correction
 *     θ̂ − θ by default ({@link WarmStart#EXTRAPOLATED}), or from θ̂_{t−1} as the paper says
 *     ({@link WarmStart#PLAIN});</li>
 * <li>the objective is σ_t / Σ π δ² (so that stop floors are in units of the body's size); the
 *     spectral step λ of frame t − 1 starts frame t (unless switched off), scaled per angle by the
 *     inverse kinematic diagonal ({@link #preconditioner}, unless switched off), and the
 *     step-decrease stop of {@link org.retarget.solve.SpgOptions} ends a frame once the next step
 *     would gain little — an absolute tolerance is never met on this flat stress (METHOD.md §3);</li>
 * <li>with {@link DgpSettings#transferCheck()} (off by default), frame t starts from the transfer
 *     angles θ_t instead when σ_t is lower there than at the warm start: the warm start follows one
 *     basin of the stress, and with the paper's inter-frame weight 1 that basin can become worse
 *     than the baseline before it disappears (demo clip: the residual rose from 0.027 to 0.085 over
 *     12 frames, then the solution jumped); the check costs two evaluations per frame, counted;
 *     with the default weight it changes the residuals of the paper's experiments by ≤ 0.3 %;</li>
 * <li>with {@link DgpSettings#footWeight()} &gt; 0 (default: the inter-frame weight; not in the
 *     paper), the foot vertices planted in the source ({@link PlantedFeet}) get one more term each,
 *     distance 0 to their transfer position, weighted footWeight × how planted they are — without
 *     them the rescaled hand–foot distances slide feet that stand still (measured: 5.7–7.5 % of
 *     height);</li>
 * <li>the inter-frame terms are weighted {@link DgpSettings#anchorWeight()} (default 3.5 × the
 *     balanced weight, 41 on CMU; the paper: 1): at 1 they are ~1e-3 of the stress, below the
 *     stop's resolution, and the output jitters (docs/dgp.md, "Jitter");</li>
 * <li>a frame whose source channel values equal the previous frame's, bit for bit, repeats the
 *     previous output frame without a solve (0 evaluations; a held pose stays held instead of
 *     creeping as each solve carries on from where the last stopped: ≤ 0.18 % of height over a
 *     static 60-frame clip);</li>
 * <li>each stage's output is {@link DeviationSmoothing smoothed}: what the solver changed relative to
 *     the transfer, over σ = {@link DgpSettings#smoothingFrames()} frames (default 1; 0: the paper's
 *     output).</li>
 * </ul>
 * Position channels are not variables: they come from the angle-transfer baseline (the {@code
 * transfer} function given to {@link #of}), so the root translation is copied or scaled as the user
 * chose, and the inter-frame terms use the same root motion.
 *
 * <p>With {@code steps = K > 1} the bone lengths go from the source's to the target's in K stages,
 * L_i = L + (i/K)(L̂ − L) ({@link #intermediate}); stage i retargets stage i − 1's output, so δ, π and
 * I are rebuilt from it. {@link StageChain#GUIDED} (the default) solves stages 1…K − 1 only to an
 * absolute floor and makes stage K the one-stage instance, started from stage K − 1's path;
 * {@link StageChain#CHAINED} is the paper's.
 *
 * <p>Memory: the instance is built one frame at a time; beyond the motions themselves the run keeps
 * a few numbers per frame ({@link FrameLog}). The frame loop ({@link StageLoop}) is the one
 * stateful place of the method.
 */
public final class DistanceRetargeting implements Retargeter {
    /** The proximal weight across rigs, per squared target height (see solveStage). */
    static final double PROXIMAL = 3e-2;

    /**
     * The preconditioner is recomputed at restarts and every this many frames (the kinematic
     * diagonal costs ~6 evaluations; the levers change slowly with the pose: every 8 frames or only
     * at restarts gave the same residuals within 1 % on the shared files)
     */
    static final int PRECONDITIONER_PERIOD = 32;

    /** Frames of the clip whose poses give the pair ratios across rigs. */
    static final int RATIO_SAMPLES = 64;

    private final DgpSettings settings;
    private final BiFunction<Motion, Skeleton, Motion> transfer;
    /** The transfer onto another rig along a correspondence; null: one tree only. */
    private final BiFunction<Motion, Correspondence, Motion> rigTransfer;

    private final int upAxis;
    private final int targetUpAxis;

    private DistanceRetargeting(DgpSettings settings, BiFunction<Motion, Skeleton, Motion> transfer,
            BiFunction<Motion, Correspondence, Motion> rigTransfer, int upAxis, int targetUpAxis) {
        this.settings = settings;
        this.transfer = transfer;
        this.rigTransfer = rigTransfer;
        this.upAxis = upAxis;
        this.targetUpAxis = targetUpAxis;
    }

    /**
     * A retargeter.
     *
     * @param transfer angle transfer: the source's channel values on the target skeleton, with the
     *     root translation copied or scaled (e.g. {@code AngleTransfer}); also used for every stage;
     *     the up axis (for {@link DgpSettings#footWeight()}) is y
     */
    public static DistanceRetargeting of(DgpSettings settings, BiFunction<Motion, Skeleton, Motion> transfer) {
        return new DistanceRetargeting(settings, transfer, null, 1, 1);
    }

    /**
     * A retargeter whose position channels follow {@code transfer}: the root translation copied or
     * scaled, non-root position channels scaled with their bones, as {@link AngleTransfer} does.
     */
    public static DistanceRetargeting of(DgpSettings settings, AngleTransfer transfer) {
        return new DistanceRetargeting(settings, (motion, skeleton) -> transfer.transfer(motion,
                Morphology.identity(motion.skeleton()).withOffsetsOf(skeleton, "the target skeleton")),
                (motion, map) -> transfer.poseTransfer(Morphology.onto(map)).transfer(motion), transfer.upAxis(),
                transfer.targetUpAxis());
    }

    /** {@link #retarget(Motion, Skeleton, IntConsumer)} as a {@link Retargeter}, with the residuals. */
    @Override
    public Retargeted retarget(Motion source, Morphology morphology) {
        DgpRun run = run(source, morphology, done -> { });
        return new Retargeted(run.output(), OptionalDouble.of(run.summary().residual()),
                OptionalDouble.of(run.summary().transferResidual()));
    }

    /** Retargets {@code source} to {@code morphology.target()}. */
    public DgpRun run(Motion source, Morphology morphology, IntConsumer progress) {
        if (!morphology.source().sameTopology(source.skeleton())) {
            throw new IllegalArgumentException("the morphology was made for another skeleton");
        }
        if (morphology.acrossRigs()) {
            return retarget(source, morphology.correspondence(), progress);
        }
        return retarget(source, morphology.target(), progress);
    }

    public DgpSettings settings() {
        return settings;
    }

    /**
     * The skeleton of stage {@code i} of {@code k} from {@code from} to {@code to} (same topology):
     * every bone's length L + (i/k)(L̂ − L), its direction that of the linearly interpolated offset
     * (for edits that only change lengths, the common direction). Stage k is {@code to} itself.
     */
    public static Skeleton intermediate(Skeleton from, Skeleton to, int i, int k) {
        if (i == k) {
            return to;
        }
        if (i == 0) {
            return from;
        }
        double f = i / (double) k;
        double[] a = from.offsets();
        double[] b = to.offsets();
        double[] o = new double[a.length];
        for (int v = 0; v < from.vertexCount(); v++) {
            double la = from.boneLength(v);
            double lb = to.boneLength(v);
            double length = la + f * (lb - la);
            double dx = a[3 * v] + f * (b[3 * v] - a[3 * v]);
            double dy = a[3 * v + 1] + f * (b[3 * v + 1] - a[3 * v + 1]);
            double dz = a[3 * v + 2] + f * (b[3 * v + 2] - a[3 * v + 2]);
            double norm = Math.sqrt(dx * dx + dy * dy + dz * dz);
            if (from.parent(v) < 0 || norm == 0) {
                o[3 * v] = dx;
                o[3 * v + 1] = dy;
                o[3 * v + 2] = dz;
            } else {
                o[3 * v] = dx / norm * length;
                o[3 * v + 1] = dy / norm * length;
                o[3 * v + 2] = dz / norm * length;
            }
        }
        return from.withOffsets(o);
    }

    /**
     * Retargets {@code source} to {@code target} (same topology).
     *
     * @param progress called with the number of frame solves done so far (of frames × steps)
     */
    public DgpRun retarget(Motion source, Skeleton target, IntConsumer progress) {
        return retarget(source, Correspondence.identity(source.skeleton()).withTarget(target), progress);
    }

    /**
     * Retargets {@code source} onto {@code map.target()}, another rig or the same tree. Across rigs
     * the stages run from the character with the clip's proportions ({@link #proportioned}) to the
     * character: stage 1 is the rig change ({@link DynDgp#across}, started from the {@link PoseTransfer}),
     * stages 2…K change only bone lengths on the character's tree.
     *
     * @param progress called with the number of frame solves done so far (of frames × steps)
     */
    public DgpRun retarget(Motion source, Correspondence map, IntConsumer progress) {
        boolean acrossRigs = !map.isIdentity();
        if (acrossRigs && rigTransfer == null) {
            throw new IllegalArgumentException("this retargeter was made without a transfer across rigs");
        }
        Skeleton target = map.target();
        int frames = source.frameCount();
        int k = settings.steps();
        double delta = settings.delta(source.skeleton().height());
        FrameLog log = new FrameLog(frames);
        long start = System.nanoTime();
        Motion stageInput = source;
        Motion baseline = null;
        // one stage: the figures are measured inside the frame loop, against the same instance
        Measures inLoop = k == 1 && settings.smoothingFrames() == 0 ? new Measures(map, log) : null;
        // the instance from the source to the final target: the one stage's, and the figures'
        Motion crossBase = acrossRigs ? rigTransfer.apply(source, map) : null;
        DynDgp oneStage = instance(map, delta, source, crossBase);
        Skeleton from = acrossRigs ? proportioned(map) : source.skeleton();
        boolean guided = settings.stageChain() == StageChain.GUIDED && k > 1;
        for (int i = 1; i <= k; i++) {
            Skeleton stageTarget = intermediate(from, target, i, k);
            Stage stage;
            // guided: the intermediate stages are a path, solved to an absolute floor
            SpgOptions spg = guided && i < k
                    ? settings.spg().withStepDecreaseFloor(DgpSettings.INTERMEDIATE_STAGE_FLOOR) : settings.spg();
            if (guided && i == k) {
                Motion base = acrossRigs ? crossBase : transfer.apply(source, target);
                stage = solveStage(source, target, oneStage, base, map, upAxis, log, progress, (i - 1) * frames, inLoop,
                        spg, stageInput);
            } else if (i == 1 && acrossRigs) {
                Correspondence stageMap = map.withTarget(stageTarget);
                Motion base = k == 1 ? crossBase : rigTransfer.apply(stageInput, stageMap);
                DynDgp dgp = k == 1 ? oneStage : instance(stageMap, delta, stageInput, base);
                stage = solveStage(stageInput, stageTarget, dgp, base, stageMap, upAxis, log, progress, 0, inLoop, spg,
                        base);
            } else {
                Correspondence stageMap = Correspondence.identity(stageInput.skeleton()).withTarget(stageTarget);
                DynDgp dgp = k == 1 ? oneStage : instance(stageMap, delta, stageInput, null);
                // after a change of rig the stage input is in the character's world
                Motion base = transfer.apply(stageInput, stageTarget);
                stage = solveStage(stageInput, stageTarget, dgp, base, stageMap,
                        acrossRigs ? targetUpAxis : upAxis, log, progress, (i - 1) * frames, inLoop, spg, base);
            }
            stageInput = stage.output();
            baseline = stage.transfer();
        }
        double seconds = (System.nanoTime() - start) / 1e9;
        Measures measures = inLoop;
        if (measures == null) {
            if (k > 1 && !guided) {
                // the chain's last baseline is the transfer of stage K − 1's output: measure against
                // the source's (a guided last stage already has it)
                baseline = acrossRigs ? crossBase : transfer.apply(source, target);
            }
            measures = measure(source, stageInput, baseline, oneStage, map, log);
        }
        measures.pairs = oneStage.pairCount();
        measures.anchors = oneStage.anchorCount();
        measures.anchorWeight = oneStage.anchorWeight();
        return new DgpRun(stageInput, baseline, log, summary(measures, log, delta, seconds), map);
    }

    /**
     * The character of {@code map} with the clip's proportions: every character bone on the tree path
     * between two mapped vertices scaled by τ/τ̂ of that path (the mean where paths share a bone),
     * the other bones (below the mapped ones) by their parent bone's factor. Stage 1 of a K-stage
     * run across rigs retargets onto this skeleton moved 1/K of the way to the character.
     */
    public static Skeleton proportioned(Correspondence map) {
        Skeleton s = map.source();
        Skeleton t = map.target();
        int n = t.vertexCount();
        double[] sum = new double[n];
        int[] count = new int[n];
        int[] sourceOf = new int[n];
        for (int v = 0; v < n; v++) {
            sourceOf[v] = map.sourceOf(v);
        }
        for (int v = 0; v < n; v++) {
            if (sourceOf[v] < 0) {
                continue;
            }
            int top = -1;
            for (int p = t.parent(v); p >= 0; p = t.parent(p)) {
                if (sourceOf[p] >= 0) {
                    top = p;
                    break;
                }
            }
            if (top < 0) {
                continue;
            }
            double here = t.pathLengthDown(top, v);
            double there = s.pathLengthDown(sourceOf[top], sourceOf[v]);
            if (here > 0 && there > 0) {
                for (int w = v; w != top; w = t.parent(w)) {
                    sum[w] += there / here;
                    count[w]++;
                }
            }
        }
        double[] factor = new double[n];
        double[] offsets = t.offsets();
        for (int v = 0; v < n; v++) {
            int p = t.parent(v);
            factor[v] = count[v] > 0 ? sum[v] / count[v] : p >= 0 ? factor[p] : 1.0;
            if (p >= 0) {
                for (int a = 0; a < 3; a++) {
                    offsets[3 * v + a] *= factor[v];
                }
            }
        }
        return t.withOffsets(offsets);
    }

    /** The output of one stage and the angle-transfer baseline it started from. */
    private record Stage(Motion output, Motion transfer) {
    }

    /**
     * Solves one stage frame by frame ({@link StageLoop}): {@code dgp} is the instance from
     * {@code source}'s skeleton to {@code target} along {@code map}, {@code base} the transfer,
     * {@code guide} what restarts start from and the warm start follows.
     */
    private Stage solveStage(Motion source, Skeleton target, DynDgp dgp, Motion base, Correspondence map,
            int sourceUp, FrameLog log, IntConsumer progress, int done, Measures measures, SpgOptions spg,
            Motion guide) {
        StageLoop loop = new StageLoop(settings, spg, source, target, dgp, base, guide, map, sourceUp, targetUpAxis,
                log, measures == null ? null : measures::frame);
        for (int t = 0; t < source.frameCount(); t++) {
            loop.frame(t);
            progress.accept(done + t + 1);
        }
        return new Stage(loop.output(), base);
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
     * The instance of the settings along {@code map}: inter-frame form, horizon and anchor weight;
     * across rigs with the pair ratios sampled from {@value #RATIO_SAMPLES} frames of {@code source}
     * and their transfer {@code base} ({@link DynDgp#across(Correspondence, double[][], double[][],
     * double, org.retarget.dgp.InterFrame, double)}).
     */
    private DynDgp instance(Correspondence map, double delta, Motion source, Motion base) {
        DynDgp dgp;
        if (map.isIdentity()) {
            dgp = DynDgp.of(map.source(), map.target(), delta, settings.interFrame(), settings.interactionHorizonFrames());
        } else {
            int frames = source.frameCount();
            int count = Math.min(RATIO_SAMPLES, frames);
            double[][] sampleSource = new double[count][];
            double[][] sampleTarget = new double[count][];
            ForwardKinematics sourceFk = new ForwardKinematics(source.skeleton());
            ForwardKinematics targetFk = new ForwardKinematics(base.skeleton());
            for (int i = 0; i < count; i++) {
                int t = count == 1 ? 0 : (int) ((long) i * (frames - 1) / (count - 1));
                sampleSource[i] = sourceFk.compute(source.frame(t)).positions().clone();
                sampleTarget[i] = targetFk.compute(base.frame(t)).positions().clone();
            }
            dgp = DynDgp.across(map, sampleSource, sampleTarget, delta, settings.interFrame(),
                    settings.interactionHorizonFrames());
        }
        return dgp.withAnchorWeight(settings.anchorWeight().resolve(dgp));
    }

    /**
     * {@code terms} plus one anchor per foot vertex planted at frame t ({@link PlantedFeet#weight}
     * > 0): distance 0 to where the angle transfer puts it ({@code transferPositions}: the source's
     * feet on the target's legs and root), weight {@code footWeight} × the planted weight.
     */
    static FrameInstance withPlantedFeet(FrameInstance terms, PlantedFeet feet, int[] footTarget, int t,
            double[] transferPositions, double footWeight) {
        int extra = 0;
        for (int i = 0; i < feet.count(); i++) {
            extra += feet.weight(t, i) > 0 && footTarget[i] >= 0 ? 1 : 0;
        }
        if (extra == 0) {
            return terms;
        }
        int k = terms.anchorCount();
        int[] v = Arrays.copyOf(terms.anchorVertex(), k + extra);
        double[] position = Arrays.copyOf(terms.anchorPosition(), 3 * (k + extra));
        double[] distance = Arrays.copyOf(terms.anchorTarget(), k + extra);
        double[] weight = Arrays.copyOf(terms.anchorPriority(), k + extra);
        int j = k;
        for (int i = 0; i < feet.count(); i++) {
            double w = feet.weight(t, i);
            if (w > 0 && footTarget[i] >= 0) {
                int u = footTarget[i];
                v[j] = u;
                System.arraycopy(transferPositions, 3 * u, position, 3 * j, 3);
                distance[j] = 0;
                weight[j] = footWeight * w;
                j++;
            }
        }
        return new FrameInstance(terms.pairA(), terms.pairB(), terms.pairTarget(), terms.pairPriority(), v, position,
                distance, weight);
    }

    /**
     * The variables (rotation channels in {@code columns}) of joints with no vertex of the instance
     * ({@code vertices}) strictly below them: their gradient is identically 0, and a spectral step
     * grown in flat directions would move them by rounding noise times a huge λ. On one tree no
     * joint is pinned (every vertex is in the instance and every joint has a child).
     */
    static boolean[] pinnedVariables(Skeleton target, int[] columns, int[] vertices) {
        int n = target.vertexCount();
        boolean[] below = new boolean[n];
        for (int v : vertices) {
            for (int p = target.parent(v); p >= 0 && !below[p]; p = target.parent(p)) {
                below[p] = true;
            }
        }
        boolean[] pinned = new boolean[columns.length];
        int v = 0;
        for (int j = 0; j < columns.length; j++) {
            while (target.channelStart(v) + target.channelCount(v) <= columns[j]) {
                v++;
            }
            pinned[j] = !below[v];
        }
        return pinned;
    }

    /** Positions {@code x} (three per vertex) turned in place by the row-major rotation {@code u}; none when null. */
    static void turn(double[] u, double[] x) {
        if (u == null) {
            return;
        }
        for (int i = 0; i < x.length; i += 3) {
            double a = x[i];
            double b = x[i + 1];
            double c = x[i + 2];
            x[i] = u[0] * a + u[1] * b + u[2] * c;
            x[i + 1] = u[3] * a + u[4] * b + u[5] * c;
            x[i + 2] = u[6] * a + u[7] * b + u[8] * c;
        }
    }

    /** {@code a} moved by a multiple of 2π into (−π, π]. */
    static double wrap(double a) {
        if (a > -Math.PI && a <= Math.PI) {
            return a;
        }
        double r = Math.IEEEremainder(a, 2 * Math.PI);
        return r <= -Math.PI ? r + 2 * Math.PI : r;
    }

    /**
     * The figures of a run with K stages or with smoothing — of the written output, not of the frame
     * loop's — measured in a pass of their own against the one-stage instance.
     */
    private Measures measure(Motion source, Motion output, Motion baseline, DynDgp dgp, Correspondence map,
            FrameLog log) {
        Skeleton target = output.skeleton();
        double[] turn = !map.isIdentity() && upAxis != targetUpAxis ? PoseTransfer.upRotation(upAxis, targetUpAxis) : null;
        Measures measures = new Measures(map, log);
        ForwardKinematics sourceFk = new ForwardKinematics(source.skeleton());
        ForwardKinematics outFk = new ForwardKinematics(target);
        ForwardKinematics baseFk = new ForwardKinematics(target);
        int sourceSize = 3 * source.skeleton().vertexCount();
        int size = 3 * target.vertexCount();
        double[] s = new double[sourceSize];
        double[] previousS = new double[sourceSize];
        double[] o = new double[size];
        double[] previousO = new double[size];
        double[] b = new double[size];
        double[] sourceRow = new double[source.skeleton().channelCount()];
        double[] row = new double[target.channelCount()];
        double[] sums = new double[3];
        for (int t = 0; t < source.frameCount(); t++) {
            System.arraycopy(sourceFk.compute(source.copyFrame(t, sourceRow)).positions(), 0, s, 0, sourceSize);
            turn(turn, s);
            System.arraycopy(outFk.compute(output.copyFrame(t, row)).positions(), 0, o, 0, size);
            System.arraycopy(baseFk.compute(baseline.copyFrame(t, row)).positions(), 0, b, 0, size);
            // the terms' sums without the terms (the figures need no inter-frame terms)
            dgp.pairSums(t == 0 ? s : previousS, s, o, b, sums);
            measures.add(t, sums[0], sums[1], sums[2], s, o, b);
            double[] swap = previousS;
            previousS = s;
            s = swap;
            swap = previousO;
            previousO = o;
            o = swap;
        }
        return measures;
    }

    private RunSummary summary(Measures m, FrameLog log, double delta, double seconds) {
        int frames = log.frameCount();
        long iterations = 0;
        long evaluations = 0;
        int maxIterations = 0;
        int maxEvaluations = 0;
        for (int t = 0; t < frames; t++) {
            iterations += log.iterations(t);
            evaluations += log.evaluations(t);
            maxIterations = Math.max(maxIterations, log.iterations(t));
            maxEvaluations = Math.max(maxEvaluations, log.evaluations(t));
        }
        double perFrame = Math.max(1, frames);
        return new RunSummary(frames, settings.steps(), m.pairs, m.anchors, m.anchorWeight, delta, iterations,
                evaluations,
                iterations / perFrame, maxIterations, evaluations / perFrame, maxEvaluations,
                m.denominator > 0 ? Math.sqrt(m.numerator / m.denominator) : 0,
                m.denominator > 0 ? Math.sqrt(m.transferNumerator / m.denominator) : 0, m.boneError,
                m.source.mean(), m.source.ratio(m.output), m.source.ratio(m.transfer), seconds,
                frames / Math.max(seconds, 1e-12));
    }

    /**
     * Accumulates, frame by frame, the residuals of the output and of the transfer against one
     * frame's terms, the largest bone-length error and the mean accelerations of source, output and
     * transfer, over the mapped vertices (on one tree: all), the source's in units of the target
     * (times {@link Correspondence#sizeRatio()}; 1 on one tree).
     */
    private static final class Measures {
        private final Skeleton target;
        private final FrameLog log;
        private final Acceleration source;
        private final Acceleration output;
        private final Acceleration transfer;
        private double numerator;
        private double transferNumerator;
        private double denominator;
        private double boneError;
        private int pairs;
        private int anchors;
        private double anchorWeight;

        Measures(Correspondence map, FrameLog log) {
            this.target = map.target();
            this.log = log;
            int[] sourceVertices = map.pairSources();
            int[] targetVertices = map.pairTargets();
            double scale = map.sizeRatio();
            this.source = new Acceleration(sourceVertices, scale);
            this.output = new Acceleration(targetVertices, 1.0);
            this.transfer = new Acceleration(targetVertices, 1.0);
        }

        void frame(int t, FrameInstance terms, double[] s, double[] o, double[] b) {
            add(t, DynDgp.weightedTargetSquares(terms), DynDgp.weightedSquaredErrors(terms, o),
                    DynDgp.weightedSquaredErrors(terms, b), s, o, b);
        }

        /** Frame t with its terms' Σ π δ² ({@code den}) and Σ π (d − δ)² at the output and the transfer. */
        void add(int t, double den, double num, double tnum, double[] s, double[] o, double[] b) {
            log.residuals(t, den > 0 ? Math.sqrt(num / den) : 0, den > 0 ? Math.sqrt(tnum / den) : 0);
            numerator += num;
            transferNumerator += tnum;
            denominator += den;
            for (int v = 0; v < target.vertexCount(); v++) {
                int p = target.parent(v);
                if (p >= 0) {
                    // the bone of the target as the frame realises it: its OFFSET, or the position
                    // channels that replace it (carried unchanged from the transfer)
                    double dx = o[3 * v] - o[3 * p];
                    double dy = o[3 * v + 1] - o[3 * p + 1];
                    double dz = o[3 * v + 2] - o[3 * p + 2];
                    double bx = b[3 * v] - b[3 * p];
                    double by = b[3 * v + 1] - b[3 * p + 1];
                    double bz = b[3 * v + 2] - b[3 * p + 2];
                    boneError = Math.max(boneError, Math.abs(Math.sqrt(dx * dx + dy * dy + dz * dz)
                            - Math.sqrt(bx * bx + by * by + bz * bz)));
                }
            }
            source.add(s);
            output.add(o);
            transfer.add(b);
        }
    }

    /**
     * Running mean of ‖x^{t+1} − 2x^t + x^{t−1}‖ over the given vertices and frames, times
     * {@code scale}, fed one frame at a time.
     */
    private static final class Acceleration {
        private final int[] vertices;
        private final double scale;
        private double sum;
        private long count;
        private double[] before;
        private double[] now;
        private int seen;

        Acceleration(int[] vertices, double scale) {
            this.vertices = vertices;
            this.scale = scale;
        }

        void add(double[] next) {
            if (before == null) {
                before = new double[next.length];
                now = new double[next.length];
            }
            if (seen >= 2) {
                for (int v : vertices) {
                    int i = 3 * v;
                    double ax = next[i] - 2 * now[i] + before[i];
                    double ay = next[i + 1] - 2 * now[i + 1] + before[i + 1];
                    double az = next[i + 2] - 2 * now[i + 2] + before[i + 2];
                    sum += scale * Math.sqrt(ax * ax + ay * ay + az * az);
                    count++;
                }
            }
            double[] swap = before;
            before = now;
            now = swap;
            System.arraycopy(next, 0, now, 0, next.length);
            seen++;
        }

        double mean() {
            return count == 0 ? 0 : sum / count;
        }

        /** other's mean over this one's (1 when both are 0). */
        double ratio(Acceleration other) {
            double m = mean();
            return m == 0 ? (other.mean() == 0 ? 1 : Double.POSITIVE_INFINITY) : other.mean() / m;
        }
    }
}
