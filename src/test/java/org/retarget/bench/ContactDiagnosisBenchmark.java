package org.retarget.bench;

import java.nio.file.Path;
import java.util.Locale;
import org.retarget.bvh.BvhReader;
import org.retarget.dgp.DynDgp;
import org.retarget.dgp.FrameInstance;
import org.retarget.dgp.InterFrame;
import org.retarget.pipeline.AngleTransfer;
import org.retarget.pipeline.DgpRun;
import org.retarget.pipeline.DistanceRetargeting;
import org.retarget.skeleton.BodyMap;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * Where a clip's contact error lies: {@code scripts/bench ContactDiagnosis FILE EDIT [VARIANT]} — per
 * pair of the EditSweep contact measure, per band of the source's distance (% of height), frames,
 * the mean |d − d_source| of dgp and of the transfer, and dgp's mean signed error;
 * {@code JAVA_OPTS=-Dwithin=0.1}: each frame with a pair within that fraction of the height, its
 * evaluations, the solve's stop reason, its intra-frame error over the transfer frame's and each
 * pair's source distance and signed errors (* where the measure counts it).
 */
public final class ContactDiagnosisBenchmark {
    private ContactDiagnosisBenchmark() {
    }

    public static void main(String[] args) {
        Path p = Path.of(args[0]);
        Motion m = BvhReader.read(p).motion();
        EditSweepBenchmark.Edit edit = EditSweepBenchmark.EDITS.stream().filter(e -> e.label().equals(args[1]))
                .findFirst().orElseThrow();
        Morphology morph = Morphology.identity(m.skeleton()).scaled(edit.specs());
        DgpRun run = DistanceRetargeting.of(JitterBenchmark.variant(args.length > 2 ? args[2] : "default"),
                AngleTransfer.of(edit.root(), 1)).run(m, morph, done -> { });
        Skeleton s = m.skeleton();
        BodyMap body = BodyMap.of(s);
        int[][] pairs = EditSweepBenchmark.Measurer.closePairs(body);
        double h = s.height();
        double[] sx = ForwardKinematics.positionsOfAllFrames(m);
        double[] ox = ForwardKinematics.positionsOfAllFrames(run.output());
        double[] tx = ForwardKinematics.positionsOfAllFrames(run.transfer());
        int stride = 3 * s.vertexCount();
        int bands = 4;
        for (int[] pair : pairs) {
            int[] n = new int[bands];
            double[] od = new double[bands];
            double[] td = new double[bands];
            double[] signed = new double[bands];
            for (int f = 0; f < m.frameCount(); f++) {
                double ds = distance(sx, f * stride, pair);
                if (ds >= 0.1 * h) {
                    continue;
                }
                int b = Math.min(bands - 1, (int) (ds / (0.1 * h / bands)));
                n[b]++;
                double e = distance(ox, f * stride, pair) - ds;
                od[b] += Math.abs(e);
                signed[b] += e;
                td[b] += Math.abs(distance(tx, f * stride, pair) - ds);
            }
            for (int b = 0; b < bands; b++) {
                if (n[b] > 0) {
                    System.out.printf(Locale.ROOT, "%-16s %-16s d %4.1f-%4.1f%%h frames %5d  dgp %6.3f (signed %+6.3f)  transfer %6.3f%n",
                            s.name(pair[0]), s.name(pair[1]), 10.0 * b / bands, 10.0 * (b + 1) / bands, n[b],
                            100 * od[b] / n[b] / h, 100 * signed[b] / n[b] / h, 100 * td[b] / n[b] / h);
                }
            }
        }
        double within = Double.parseDouble(System.getProperty("within", "0"));
        if (within > 0) {
            // every frame with a measured pair within `within` × height (* where the measure counts one):
            // the source's distance, dgp's and the transfer's signed error, % of height
            for (int f = 0; f < m.frameCount(); f++) {
                StringBuilder sb = new StringBuilder();
                boolean counted = false;
                for (int[] pair : pairs) {
                    double ds = distance(sx, f * stride, pair);
                    if (ds < within * h) {
                        counted |= ds < 0.1 * h;
                        sb.append(String.format(Locale.ROOT, "  %s-%s %.2f: dgp %+.3f tr %+.3f", s.name(pair[0]),
                                s.name(pair[1]), 100 * ds / h, 100 * (distance(ox, f * stride, pair) - ds) / h,
                                100 * (distance(tx, f * stride, pair) - ds) / h));
                    }
                }
                if (sb.length() > 0) {
                    System.out.printf(Locale.ROOT, "frame %5d %s evals %3d %-18s e/e~ %5.2f%s%n", f, counted ? "*" : " ",
                            run.frames().evaluations(f), run.frames().stopReason(f).map(Enum::name).orElse("-"),
                            run.frames().residual(f) / run.frames().transferResidual(f), sb);
                }
            }
        }
        // the weight the contact pairs carry at the source's closest frame of the first pair
        DynDgp dgp = DynDgp.of(s, morph.target(), 0.1 * h, InterFrame.POSITION);
        int closest = 0;
        for (int f = 0; f < m.frameCount(); f++) {
            if (distance(sx, f * stride, pairs[0]) < distance(sx, closest * stride, pairs[0])) {
                closest = f;
            }
        }
        FrameInstance terms = dgp.firstFrame(java.util.Arrays.copyOfRange(sx, closest * stride, (closest + 1) * stride));
        int[] part = new int[s.vertexCount()];
        for (int v = 0; v < part.length; v++) {
            for (int i = 0; i < body.arms().size(); i++) {
                int hand = body.arms().get(i).hand();
                if (hand >= 0 && (v == hand || body.isAncestor(hand, v))) {
                    part[v] = 1 + i;
                }
            }
            if (body.head() >= 0 && (v == body.head() || body.isAncestor(body.head(), v))) {
                part[v] = -1;
            }
        }
        double all = 0;
        double contact = 0;
        int count = 0;
        for (int e = 0; e < terms.pairCount(); e++) {
            all += terms.pairPriority()[e];
            int pa = part[terms.pairA()[e]];
            int pb = part[terms.pairB()[e]];
            if (pa != pb && pa != 0 && pb != 0 && (pa > 0 || pb > 0)) {
                contact += terms.pairPriority()[e];
                count++;
            }
        }
        System.out.printf(Locale.ROOT, "frame %d: %d hand-hand/hand-head pairs of %d, their priority %.1f of %.1f;"
                + " balanced weight %.2f (posture on an arm vertex 0.1 x, inter-frame 3.5 x)%n", closest, count,
                terms.pairCount(), contact, all, dgp.balancedAnchorWeight());
        if (Boolean.getBoolean("frames")) {
            int n = s.vertexCount();
            double[] excess = new double[m.frameCount()];
            double[] transferExcess = new double[m.frameCount()];
            for (int f = 1; f + 1 < m.frameCount(); f++) {
                for (int v = 0; v < n; v++) {
                    excess[f] += acc(ox, f, stride, v) - acc(sx, f, stride, v);
                    transferExcess[f] += acc(tx, f, stride, v) - acc(sx, f, stride, v);
                }
            }
            Integer[] order = new Integer[m.frameCount()];
            for (int f = 0; f < order.length; f++) {
                order[f] = f;
            }
            java.util.Arrays.sort(order, (a, b) -> Double.compare(excess[b], excess[a]));
            double total = java.util.Arrays.stream(excess).sum();
            System.out.printf(Locale.ROOT, "acceleration excess total %.4f (transfer %.4f)%n", total,
                    java.util.Arrays.stream(transferExcess).sum());
            for (int i = 0; i < Math.min(20, order.length); i++) {
                int f = order[i];
                StringBuilder sb = new StringBuilder();
                for (int[] pair : pairs) {
                    sb.append(String.format(Locale.ROOT, " %.1f", 100 * distance(sx, f * stride, pair) / h));
                }
                System.out.printf(Locale.ROOT, "frame %4d excess %.4f (transfer %.4f) source distances %%h:%s%n", f,
                        excess[f], transferExcess[f], sb);
            }
        }
        System.out.println(run.summary());
    }

    private static double acc(double[] x, int f, int stride, int v) {
        double sum = 0;
        for (int c = 0; c < 3; c++) {
            int i = f * stride + 3 * v + c;
            double a = x[i + stride] - 2 * x[i] + x[i - stride];
            sum += a * a;
        }
        return Math.sqrt(sum);
    }

    private static double distance(double[] x, int at, int[] pair) {
        double sum = 0;
        for (int c = 0; c < 3; c++) {
            double d = x[at + 3 * pair[0] + c] - x[at + 3 * pair[1] + c];
            sum += d * d;
        }
        return Math.sqrt(sum);
    }
}
