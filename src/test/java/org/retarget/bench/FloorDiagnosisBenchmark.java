package org.retarget.bench;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import org.retarget.bvh.BvhReader;
import org.retarget.dgp.DynDgp;
import org.retarget.dgp.FrameInstance;
import org.retarget.dgp.InterFrame;
import org.retarget.pipeline.AngleTransfer;
import org.retarget.pipeline.DgpRun;
import org.retarget.pipeline.DistanceRetargeting;
import org.retarget.pipeline.FrameAccelerations;
import org.retarget.skeleton.BodyMap;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * Where a clip's residual and contact error lie, frame by frame and by kind of pair, for outputs of
 * several variants against the transfer: {@code scripts/bench FloorDiagnosis FILE EDIT [VARIANT ...]}
 * (default: {@code default nofloor}). Per frame: each output's intra-frame error Σπ(d − δ)² of the
 * paper's instance over the transfer frame's ({@code e/ẽ}) and its EditSweep contact error (Σ over
 * the measure's pairs within 10 % of height of |d' − d|, % of height); then per kind of pair (hand,
 * arm, head, trunk, legs of either end) Σ_t π(d − δ)² of each output and of the transfer.
 * {@code -Dframes=false} leaves out the frame table; {@code -Dacc=N} lists each output's N frames of
 * the largest acceleration over the larger of the source's and the transfer's ({@link FrameAccelerations}).
 */
public final class FloorDiagnosisBenchmark {
    private FloorDiagnosisBenchmark() {
    }

    public static void main(String[] args) {
        Path p = Path.of(args[0]);
        Motion m = BvhReader.read(p).motion();
        EditSweepBenchmark.Edit edit = EditSweepBenchmark.EDITS.stream().filter(e -> e.label().equals(args[1]))
                .findFirst().orElseThrow();
        List<String> variants = args.length > 2 ? List.of(args).subList(2, args.length) : List.of("default", "nofloor");
        Morphology morph = Morphology.identity(m.skeleton()).scaled(edit.specs());
        Skeleton s = m.skeleton();
        double h = s.height();
        DynDgp paper = DynDgp.of(s, morph.target(), 0.1 * h, InterFrame.POSITION);
        int[][] close = EditSweepBenchmark.Measurer.closePairs(BodyMap.of(s));
        int frames = m.frameCount();
        int stride = 3 * s.vertexCount();
        double[] sx = ForwardKinematics.positionsOfAllFrames(m);
        List<double[]> outputs = new ArrayList<>();
        double[] tx = null;
        int worstFrames = Integer.getInteger("acc", 0);
        for (String v : variants) {
            DgpRun run = DistanceRetargeting.of(JitterBenchmark.variant(v), AngleTransfer.of(edit.root(), 1)).run(m,
                    morph, done -> { });
            outputs.add(ForwardKinematics.positionsOfAllFrames(run.output()));
            tx = ForwardKinematics.positionsOfAllFrames(run.transfer());
            System.out.println(v + ": " + run.summary().meanEvaluations() + " ev/f, acc " + run.summary().accelerationRatio()
                    + " (transfer " + run.summary().transferAccelerationRatio() + ")");
            FrameAccelerations.Worst[] ranked = FrameAccelerations.ranked(run.output(), m, run.transfer());
            for (int i = 0; i < Math.min(worstFrames, ranked.length); i++) {
                FrameAccelerations.Worst w = ranked[i];
                System.out.printf(Locale.ROOT, "  frame %5d acc %.4f / max(source %.4f, transfer %.4f) = %.2f%n", w.frame(),
                        w.output(), w.source(), w.transfer(), w.ratio());
            }
        }
        outputs.add(tx);
        int k = outputs.size();
        String[] kind = kinds(BodyMap.of(s));
        Map<String, double[]> byKind = new TreeMap<>();
        double[] total = new double[k];
        double[] contact = new double[k];
        int contactCount = 0;
        double den = 0;
        boolean table = !"false".equals(System.getProperty("frames"));
        if (table) {
            StringBuilder head = new StringBuilder("frame  minD%h");
            for (String v : variants) {
                head.append(String.format(Locale.ROOT, " %9s e/ẽ cont", v));
            }
            System.out.println(head + "  transfer: ẽ cont");
        }
        for (int t = 0; t < frames; t++) {
            double[] x = slice(sx, t, stride);
            double[] xp = slice(sx, Math.max(0, t - 1), stride);
            FrameInstance terms = paper.nextFrame(xp, x, slice(tx, Math.max(0, t - 1), stride), slice(tx, t, stride));
            den += DynDgp.weightedTargetSquares(terms);
            double[] e = new double[k];
            double[] c = new double[k];
            double minD = Double.POSITIVE_INFINITY;
            for (int[] pair : close) {
                minD = Math.min(minD, ForwardKinematics.distance(x, pair[0], pair[1]));
            }
            for (int i = 0; i < k; i++) {
                double[] y = slice(outputs.get(i), t, stride);
                for (int q = 0; q < terms.pairCount(); q++) {
                    double r = ForwardKinematics.distance(y, terms.pairA()[q], terms.pairB()[q]) - terms.pairTarget()[q];
                    double w = terms.pairPriority()[q] * r * r;
                    e[i] += w;
                    String key = key(kind, terms.pairA()[q], terms.pairB()[q]);
                    byKind.computeIfAbsent(key, z -> new double[k])[i] += w;
                }
                for (int[] pair : close) {
                    double d = ForwardKinematics.distance(x, pair[0], pair[1]);
                    if (d < 0.1 * h) {
                        c[i] += 100 * Math.abs(ForwardKinematics.distance(y, pair[0], pair[1]) - d) / h;
                    }
                }
                total[i] += e[i];
                contact[i] += c[i];
            }
            for (int[] pair : close) {
                if (ForwardKinematics.distance(x, pair[0], pair[1]) < 0.1 * h) {
                    contactCount++;
                }
            }
            if (table) {
                StringBuilder row = new StringBuilder(String.format(Locale.ROOT, "%5d %6.1f", t, 100 * minD / h));
                for (int i = 0; i + 1 < k; i++) {
                    row.append(String.format(Locale.ROOT, " %13.2f %5.2f", e[i] / e[k - 1], c[i]));
                }
                row.append(String.format(Locale.ROOT, "  %.3g %5.2f", e[k - 1], c[k - 1]));
                System.out.println(row);
            }
        }
        StringBuilder sum = new StringBuilder("residual:");
        for (int i = 0; i < k; i++) {
            sum.append(String.format(Locale.ROOT, " %s %.5f (contact %.3f)", i + 1 < k ? variants.get(i) : "transfer",
                    Math.sqrt(total[i] / den), contact[i] / Math.max(1, contactCount)));
        }
        System.out.println(sum);
        System.out.println("kind of pair: Σπ(d−δ)² / Σ over all of the transfer's, per output (variants..., transfer)");
        for (Map.Entry<String, double[]> en : byKind.entrySet()) {
            StringBuilder row = new StringBuilder(String.format(Locale.ROOT, "%-14s", en.getKey()));
            for (double v : en.getValue()) {
                row.append(String.format(Locale.ROOT, " %7.4f", v / total[k - 1]));
            }
            System.out.println(row);
        }
    }

    /** Per vertex: hand (wrist and below), arm (clavicle to forearm), head, leg or trunk, with side. */
    private static String[] kinds(BodyMap body) {
        Skeleton s = body.skeleton();
        String[] kind = new String[s.vertexCount()];
        for (int v = 0; v < kind.length; v++) {
            kind[v] = "trunk";
            for (BodyMap.Arm a : body.arms()) {
                int top = a.clavicle() >= 0 ? a.clavicle() : a.upperArm();
                String side = a.side().word().substring(0, 1);
                if (a.hand() >= 0 && (v == a.hand() || body.isAncestor(a.hand(), v))) {
                    kind[v] = side + "hand";
                } else if (top >= 0 && (v == top || body.isAncestor(top, v))) {
                    kind[v] = side + "arm";
                }
            }
            for (BodyMap.Leg l : body.legs()) {
                if (l.thigh() >= 0 && (v == l.thigh() || body.isAncestor(l.thigh(), v))) {
                    kind[v] = "legs";
                }
            }
            if (body.head() >= 0 && (v == body.head() || body.isAncestor(body.head(), v))) {
                kind[v] = "head";
            }
        }
        return kind;
    }

    private static String key(String[] kind, int a, int b) {
        String x = kind[a];
        String y = kind[b];
        return x.compareTo(y) <= 0 ? x + "-" + y : y + "-" + x;
    }

    private static double[] slice(double[] all, int t, int stride) {
        return java.util.Arrays.copyOfRange(all, t * stride, (t + 1) * stride);
    }
}
