package org.retarget.pipeline;

import java.util.concurrent.Executor;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.function.BiFunction;
import java.util.function.IntConsumer;
import org.retarget.dgp.DynDgp;
import org.retarget.skeleton.Correspondence;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;
import org.retarget.solve.SpgOptions;

/**
 * Distance-based retargeting (Section IV), the one entry point of the method ({@link #run}): for
 * every frame t the stress σ_t of the {@link DynDgp} instance is minimised over the frame's rotation
 * channels on the target skeleton. The parts, each with its own class and tests:
 * <ul>
 * <li>the frame loop of a stage, {@link StageLoop}: the frame's terms, its start, its solve; a
 *     frame whose source repeats the previous one bit for bit repeats the previous output;</li>
 * <li>the start θ0, {@link WarmStartPredictor}: frame 1 and restarts from the original angles
 *     (Section IV: "the very first frame"), frame t from θ̂_{t−1} moved as {@link WarmStart} says
 *     (the paper: {@link WarmStart#PLAIN});</li>
 * <li>the solve, {@link FrameSolver}: SPG on σ_t / Σ π δ², preconditioned, with the spectral step
 *     carried over and the optional transfer check;</li>
 * <li>the planted feet, {@link FootTerms} over {@link PlantedFeet} (weight
 *     {@link DgpSettings#footWeight()}; not in the paper);</li>
 * <li>on one tree, the joints the edit reaches, {@link EditReach}: the others keep the transfer's
 *     rotations, and on a trunk edit the limbs hanging off the trunk keep the transfer's world
 *     rotations ({@link DgpSettings#editReach()}; not in the paper);</li>
 * <li>the smoothing of each stage's output, {@link DeviationSmoothing}: what the solver changed
 *     relative to the transfer, over σ = {@link DgpSettings#smoothingFrames()} frames (0: the
 *     paper's output);</li>
 * <li>on one tree, the clip floor of the last stage, {@link ClipFloor}: a clip above the transfer's
 *     residual has its frames above the transfer's moved toward it ({@link DgpSettings#clipFloor()};
 *     not in the paper);</li>
 * <li>the figures, {@link RunFigures}: measured on the written output against the one-stage
 *     instance, whatever the stages and the smoothing.</li>
 * </ul>
 * Position channels are not variables: they come from the angle-transfer baseline, so the root
 * translation is copied or scaled as the user chose, and the inter-frame terms use the same root
 * motion. The inter-frame terms are weighted {@link DgpSettings#anchorWeight()}. Why each default is
 * what it is, with the measurements: docs/dgp.md.
 *
 * <p>With {@code steps = K > 1} the bone lengths go from the source's to the target's in K stages,
 * L_i = L + (i/K)(L̂ − L) ({@link #intermediate}); stage i retargets stage i − 1's output, so δ, π and
 * I are rebuilt from it. {@link StageChain#GUIDED} (the default) solves stages 1…K − 1 only to an
 * absolute floor and makes stage K the one-stage instance, started from stage K − 1's path;
 * {@link StageChain#CHAINED} is the paper's. Across rigs the stages run from the character with the
 * clip's proportions ({@link #proportioned}) to the character.
 *
 * <p>Memory: the instance is built one frame at a time; beyond the motions themselves the run keeps
 * a few numbers per frame ({@link FrameLog}). Immutable and safe to share between threads: every run
 * has its own {@link StageLoop}s.
 */
public final class DistanceRetargeting {
    /** Frames of the clip whose poses give the pair ratios across rigs. */
    static final int RATIO_SAMPLES = 64;

    private final DgpSettings settings;
    private final BiFunction<Motion, Skeleton, Motion> transfer;
    /** The transfer onto another rig along a correspondence; null: one tree only. */
    private final BiFunction<Motion, Correspondence, Motion> rigTransfer;

    private final int upAxis;
    private final int targetUpAxis;
    /** The threads one run may use: 1, or 2 (the output smoothed on a helper thread, {@link StageOutput}). */
    private final int threads;

    private DistanceRetargeting(DgpSettings settings, BiFunction<Motion, Skeleton, Motion> transfer,
            BiFunction<Motion, Correspondence, Motion> rigTransfer, int upAxis, int targetUpAxis, int threads) {
        this.settings = settings;
        this.transfer = transfer;
        this.rigTransfer = rigTransfer;
        this.upAxis = upAxis;
        this.targetUpAxis = targetUpAxis;
        this.threads = threads;
    }

    /** The threads a run uses by default: 2 (a helper thread) when the machine has two cores or more. */
    static int defaultThreads() {
        return Math.min(2, Runtime.getRuntime().availableProcessors());
    }

    /**
     * This retargeter with runs on at most {@code threads} threads (at least 1; a batch running one
     * job per core gives each 1). The output does not depend on it.
     */
    public DistanceRetargeting withThreads(int threads) {
        if (threads < 1) {
            throw new IllegalArgumentException("threads must be >= 1, was " + threads);
        }
        return new DistanceRetargeting(settings, transfer, rigTransfer, upAxis, targetUpAxis, Math.min(2, threads));
    }

    /** The threads one run uses. */
    public int threads() {
        return threads;
    }

    /**
     * A retargeter whose position channels follow {@code transfer}: the root translation copied or
     * scaled, non-root position channels scaled with their bones, as {@link AngleTransfer} does.
     */
    public static DistanceRetargeting of(DgpSettings settings, AngleTransfer transfer) {
        return new DistanceRetargeting(settings, (motion, skeleton) -> transfer.transfer(motion,
                Morphology.identity(motion.skeleton()).withOffsetsOf(skeleton, "the target skeleton")),
                (motion, map) -> transfer.poseTransfer(Morphology.onto(map)).transfer(motion), transfer.upAxis(),
                transfer.targetUpAxis(), defaultThreads());
    }

    /**
     * A retargeter on one tree whose baseline is {@code transfer} (the source's channel values on the
     * target skeleton, also used for every stage), the clip's up axis {@code upAxis}.
     */
    static DistanceRetargeting of(DgpSettings settings, BiFunction<Motion, Skeleton, Motion> transfer, int upAxis) {
        return new DistanceRetargeting(settings, transfer, null, upAxis, upAxis, defaultThreads());
    }

    /**
     * Retargets {@code source} to {@code morphology.target()}: on the same tree, or onto another rig
     * along {@code morphology.correspondence()}.
     *
     * @param progress called with the number of frame solves done so far (of frames × steps)
     */
    public DgpRun run(Motion source, Morphology morphology, IntConsumer progress) {
        if (!morphology.source().sameTopology(source.skeleton())) {
            throw new IllegalArgumentException("the morphology was made for another skeleton");
        }
        Correspondence map = morphology.acrossRigs() ? morphology.correspondence()
                : Correspondence.identity(source.skeleton()).withTarget(morphology.target());
        return run(source, map, progress);
    }

    public DgpSettings settings() {
        return settings;
    }

    /**
     * The skeleton of stage {@code i} of {@code k} from {@code from} to {@code to} (same topology):
     * every bone's length L + (i/k)(L̂ − L), its direction that of the linearly interpolated offset
     * (for edits that only change lengths, the common direction). Stage k is {@code to} itself.
     */
    static Skeleton intermediate(Skeleton from, Skeleton to, int i, int k) {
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
     * Retargets {@code source} onto {@code map.target()}, another rig or the same tree. Across rigs
     * the stages run from the character with the clip's proportions ({@link #proportioned}) to the
     * character: stage 1 is the rig change ({@link DynDgp#across}, started from the {@link PoseTransfer}),
     * stages 2…K change only bone lengths on the character's tree.
     */
    private DgpRun run(Motion source, Correspondence map, IntConsumer progress) {
        boolean acrossRigs = !map.isIdentity();
        if (acrossRigs && rigTransfer == null) {
            throw new IllegalArgumentException("this retargeter was made without a transfer across rigs");
        }
        ExecutorService helper = threads > 1 ? Executors.newSingleThreadExecutor(r -> {
            Thread thread = new Thread(r, "retarget-smoothing");
            thread.setDaemon(true);
            return thread;
        }) : null;
        try {
            return run(source, map, progress, helper);
        } finally {
            if (helper != null) {
                // after a failed solve, blocks still queued are dropped
                helper.shutdownNow();
            }
        }
    }

    /** {@link #run(Motion, Correspondence, IntConsumer)} with {@code helper} as the smoothing's thread (null: the caller's). */
    DgpRun run(Motion source, Correspondence map, IntConsumer progress, Executor helper) {
        boolean acrossRigs = !map.isIdentity();
        Skeleton target = map.target();
        int frames = source.frameCount();
        int k = settings.steps();
        double delta = settings.delta(source.skeleton().height());
        FrameLog log = new FrameLog(frames);
        long start = System.nanoTime();
        Motion stageInput = source;
        Motion baseline = null;
        // the instance from the source to the final target: the one stage's, and the figures'
        Motion crossBase = acrossRigs ? rigTransfer.apply(source, map) : null;
        DynDgp oneStage = instance(map, delta, source, crossBase);
        Skeleton from = acrossRigs ? proportioned(map) : source.skeleton();
        boolean guided = settings.stageChain() == StageChain.GUIDED && k > 1;
        // a last stage on the one-stage instance and the baseline, smoothed and floored, measures the
        // figures as it floors (no second pass); else RunFigures' pass after the stages
        RunFigures measured = settings.smoothingFrames() > 0 && (k == 1 || guided)
                ? RunFigures.accumulating(map, log) : null;
        // the edit's reach, the clip's floor and the contact pairs are the one-tree method's: across
        // rigs no stage has them; the clip's floor is the last stage's, when that stage solves the
        // one-stage instance
        DgpSettings lastStage = acrossRigs ? settings.withEditReach(false).withClipFloor(false).withContactWeight(0)
                : k == 1 || guided ? settings : settings.withClipFloor(false);
        boolean clipFloored = false;
        for (int i = 1; i <= k; i++) {
            Skeleton stageTarget = intermediate(from, target, i, k);
            RunFigures stageFigures = i == k ? measured : null;
            DgpSettings stageSettings = i == k ? lastStage : lastStage.withClipFloor(false);
            Stage stage;
            // guided: the intermediate stages are a path, solved to an absolute floor
            SpgOptions spg = guided && i < k
                    ? settings.spg().withStepDecreaseFloor(DgpSettings.INTERMEDIATE_STAGE_FLOOR) : settings.spg();
            if (guided && i == k) {
                Motion base = acrossRigs ? crossBase : transfer.apply(source, target);
                stage = solveStage(stageSettings, source, target, oneStage, base, map, upAxis, log, progress,
                        (i - 1) * frames, spg, stageInput, helper, stageFigures);
            } else if (i == 1 && acrossRigs) {
                Correspondence stageMap = map.withTarget(stageTarget);
                Motion base = k == 1 ? crossBase : rigTransfer.apply(stageInput, stageMap);
                DynDgp dgp = k == 1 ? oneStage : instance(stageMap, delta, stageInput, base);
                stage = solveStage(stageSettings, stageInput, stageTarget, dgp, base, stageMap, upAxis, log,
                        progress, 0, spg, base, helper, stageFigures);
            } else {
                Correspondence stageMap = Correspondence.identity(stageInput.skeleton()).withTarget(stageTarget);
                DynDgp dgp = k == 1 ? oneStage : instance(stageMap, delta, stageInput, null);
                // after a change of rig the stage input is in the character's world
                Motion base = transfer.apply(stageInput, stageTarget);
                stage = solveStage(stageSettings, stageInput, stageTarget, dgp, base, stageMap,
                        acrossRigs ? targetUpAxis : upAxis, log, progress, (i - 1) * frames, spg, base, helper,
                        stageFigures);
            }
            stageInput = stage.output();
            baseline = stage.transfer();
            clipFloored = stage.clipFloored();
        }
        double seconds = (System.nanoTime() - start) / 1e9;
        if (k > 1 && !guided) {
            // the chain's last baseline is the transfer of stage K − 1's output: measure against
            // the source's (a guided last stage already has it)
            baseline = acrossRigs ? crossBase : transfer.apply(source, target);
        }
        double[] turn = acrossRigs && upAxis != targetUpAxis ? PoseTransfer.upRotation(upAxis, targetUpAxis) : null;
        // the clip floor moved frames after the figures were fed: measure the output as written
        RunFigures figures = measured != null && !clipFloored ? measured
                : RunFigures.measure(source, stageInput, baseline, oneStage, map, turn, log);
        return new DgpRun(stageInput, baseline, log, figures.summary(log, k, oneStage, delta, seconds), map);
    }

    /**
     * The character of {@code map} with the clip's proportions: every character bone on the tree path
     * between two mapped vertices scaled by τ/τ̂ of that path (the mean where paths share a bone),
     * the other bones (below the mapped ones) by their parent bone's factor. Stage 1 of a K-stage
     * run across rigs retargets onto this skeleton moved 1/K of the way to the character.
     */
    static Skeleton proportioned(Correspondence map) {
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

    /** The output of one stage, the angle-transfer baseline it started from, and whether the clip floor moved it. */
    private record Stage(Motion output, Motion transfer, boolean clipFloored) {
    }

    /**
     * Solves one stage frame by frame ({@link StageLoop}): {@code dgp} is the instance from
     * {@code source}'s skeleton to {@code target} along {@code map}, {@code base} the transfer,
     * {@code guide} what restarts start from and the warm start follows, {@code helper} the thread
     * its output is smoothed on (null: this one), {@code figures} fed the run's figures as the
     * output is floored (null: none).
     */
    private Stage solveStage(DgpSettings stageSettings, Motion source, Skeleton target, DynDgp dgp, Motion base,
            Correspondence map, int sourceUp, FrameLog log, IntConsumer progress, int done, SpgOptions spg, Motion guide,
            Executor helper, RunFigures figures) {
        StageLoop loop = new StageLoop(stageSettings, spg, source, target, dgp, base, guide, map, sourceUp,
                targetUpAxis, log, helper, figures);
        for (int t = 0; t < source.frameCount(); t++) {
            loop.frame(t);
            progress.accept(done + t + 1);
        }
        Motion output = loop.output();
        return new Stage(output, base, loop.clipFloored());
    }

    /**
     * The instance of the settings along {@code map}: inter-frame form and anchor weight, the paper's
     * unbounded horizon of the interaction distance (the figures' and the floors'; each stage's solve
     * looks the settings' horizon ahead, {@link StageLoop});
     * across rigs with the pair ratios sampled from {@value #RATIO_SAMPLES} frames of {@code source}
     * and their transfer {@code base} ({@link DynDgp#across(Correspondence, double[][], double[][],
     * double, org.retarget.dgp.InterFrame, double)}).
     */
    private DynDgp instance(Correspondence map, double delta, Motion source, Motion base) {
        DynDgp dgp;
        if (map.isIdentity()) {
            dgp = DynDgp.of(map.source(), map.target(), RootTranslation.translatedJoint(source), delta,
                    settings.interFrame(), Double.POSITIVE_INFINITY);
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
                    Double.POSITIVE_INFINITY);
        }
        return dgp.withAnchorWeight(settings.anchorWeight().resolve(dgp));
    }
}
