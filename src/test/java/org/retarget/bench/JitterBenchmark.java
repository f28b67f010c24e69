package org.retarget.bench;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.retarget.analysis.ContactOptions;
import org.retarget.pipeline.AnchorWeight;
import org.retarget.pipeline.AngleTransfer;
import org.retarget.pipeline.ContactKept;
import org.retarget.pipeline.DgpRun;
import org.retarget.pipeline.DgpSettings;
import org.retarget.pipeline.DistanceRetargeting;
import org.retarget.pipeline.RootTranslation;
import org.retarget.pipeline.RunReport;
import org.retarget.pipeline.StageChain;
import org.retarget.pipeline.WarmStart;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * Where the dgp output's acceleration comes from: {@code scripts/bench Jitter [variant ...]}. For the
 * demo clip, cmu/13_26 and cmu/05_20 (clavicles × 0.7) and each named variant of the settings: residual
 * (dgp, transfer), acceleration ratio over the source's, split by body part (arms = the subtrees of the
 * shoulders, legs = the subtrees of the hips, the rest = torso and head) as the part's share of the
 * excess and its own ratio, the share of the excess in the 12 worst frames, contact error, evaluations
 * per frame, foot drift (largest distance of a foot or toe vertex of the output from its transfer
 * position, in % of height, over all frames ({@code foot%}) and over the frames where the source's
 * foot vertex is fully planted ({@code footP%}, {@link org.retarget.pipeline.PlantedFeet}); the
 * transfer keeps the source's legs and root). All counts, no timings. JVM properties (via
 * {@code JAVA_OPTS}): {@code -Dclips=a,b} (paths under ../shared/data/bvh, or testdata/...),
 * {@code -Dfactor=0.7}, {@code -Dsteps=1}, {@code -Dframes=true} (print the 20 frames with the
 * largest excess), {@code -Dexclude=300-315,130-150} (frames left out of the acceleration sums).
 * Variants: {@link #variant}. Example: {@code scripts/bench Jitter default aw1-feet1-t0.003-check-sm0}.
 */
public final class JitterBenchmark {

    private JitterBenchmark() {
    }

    /**
     * The settings a variant name stands for: {@code default}, or the defaults changed by
     * {@code -}-separated tokens, applied in order: {@code awW} (inter-frame weight W), {@code awNx}
     * (N × the balanced weight), {@code aw-balanced}, {@code feetW} (planted-feet weight W),
     * {@code feet} (the inter-frame weight), {@code no-feet}, {@code tX} (relative stop X; {@code t0}: off), {@code sdX} (step-decrease stop X),
     * {@code smS} (smoothing σ = S frames), {@code pwN} (posture terms N × balanced; {@code pw0}: off), {@code cwK} (contact pairs' weight K; {@code cw0}: off), {@code ihS} (the interaction distance's horizon, S seconds), {@code check} / {@code nocheck} (transfer check), {@code reach} / {@code noreach} (edit reach), {@code floor} / {@code nofloor} (the clip's floor at the transfer), {@code twist} / {@code notwist} (the turn no distance sees at the transfer's),
     * {@code paper} (weight 1, no feet, no smoothing, no posture terms, no contact pairs, the solve's turns). Example: {@code aw80-t0.01-feet-sm2}; the old
     * defaults: {@code aw1-feet1-t0.003-check-sm0}.
     */
    static DgpSettings variant(String name) {
        DgpSettings s = DgpSettings.defaults();
        if (name.equals("default")) {
            return s;
        }
        String normalised = name.replace("no-feet", "nofeet").replace("aw-balanced", "awbalanced");
        for (String token : normalised.split("-(?=[a-z])")) {
            if (token.equals("paper")) {
                s = s.withAnchorWeight(1).withFootWeight(0).withSmoothingFrames(0).withPostureWeight(0)
                        .withEditReach(false).withClipFloor(false).withContactWeight(0).withTwistToTransfer(false);
            } else if (token.equals("twist") || token.equals("notwist")) {
                s = s.withTwistToTransfer(token.equals("twist"));
            } else if (token.startsWith("ih")) {
                s = s.withInteractionHorizon(Double.parseDouble(token.substring(2)));
            } else if (token.startsWith("cw")) {
                s = s.withContactWeight(Double.parseDouble(token.substring(2)));
            } else if (token.equals("awbalanced")) {
                s = s.withAnchorWeight(AnchorWeight.balanced(1));
            } else if (token.startsWith("aw") && token.endsWith("x")) {
                s = s.withAnchorWeight(AnchorWeight.balanced(Double.parseDouble(token.substring(2, token.length() - 1))));
            } else if (token.startsWith("aw")) {
                s = s.withAnchorWeight(Double.parseDouble(token.substring(2)));
            } else if (token.equals("feet")) {
                s = s.withFootWeightOfTheInterFrameTerms();
            } else if (token.equals("nofeet")) {
                s = s.withFootWeight(0);
            } else if (token.startsWith("feet")) {
                s = s.withFootWeight(Double.parseDouble(token.substring(4)));
            } else if (token.equals("floor") || token.equals("nofloor")) {
                s = s.withClipFloor(token.equals("floor"));
            } else if (token.equals("reach") || token.equals("noreach")) {
                s = s.withEditReach(token.equals("reach"));
            } else if (token.equals("check") || token.equals("nocheck")) {
                s = s.withTransferCheck(token.equals("check"));
            } else if (token.startsWith("t")) {
                s = s.withSpg(s.spg().withRelativeDecreaseTolerance(Double.parseDouble(token.substring(1))));
            } else if (token.equals("pc") || token.equals("nopc")) {
                s = s.withPrecondition(token.equals("pc"));
            } else if (token.equals("chained") || token.equals("guided")) {
                s = s.withStageChain(token.equals("chained") ? StageChain.CHAINED : StageChain.GUIDED);
            } else if (token.equals("predicted") || token.equals("extrapolated")) {
                s = s.withWarmStart(token.equals("predicted") ? WarmStart.PREDICTED : WarmStart.EXTRAPOLATED);
            } else if (token.startsWith("sd")) {
                s = s.withSpg(s.spg().withStepDecreaseTolerance(Double.parseDouble(token.substring(2))));
            } else if (token.startsWith("pw")) {
                s = s.withPostureWeight(Double.parseDouble(token.substring(2)));
            } else if (token.startsWith("sm")) {
                s = s.withSmoothingFrames(Double.parseDouble(token.substring(2)));
            } else {
                throw new IllegalArgumentException("unknown token " + token + " in variant " + name);
            }
        }
        return s;
    }

    public static void main(String[] args) {
        List<String> names = args.length == 0 ? List.of("default") : Arrays.asList(args);
        String clipsProp = System.getProperty("clips", "testdata/demo_contact.bvh,cmu/13_26_gzcommon.bvh,cmu/05_20.bvh");
        double factor = Double.parseDouble(System.getProperty("factor", "0.7"));
        int steps = Integer.getInteger("steps", 1);
        List<DgpCases.Clip> clips = DgpCases.clips(clipsProp.split(","));
        System.out.println(String.format(Locale.ROOT, "%-22s %-22s %7s %7s %6s %6s %6s %6s %6s %6s %6s %6s %6s %6s %6s %6s",
                "clip", "variant", "resid", "transf", "acc", "armSh", "legSh", "torSh", "armR", "legR", "torR",
                "top12", "cont%", "ev/f", "foot%", "footP%"));
        for (DgpCases.Clip clip : clips) {
            Morphology m = DgpCases.shoulders(clip.motion(), factor);
            double threshold = clip.label().startsWith("demo") ? 0.05 : 0.1;
            for (String name : names) {
                DgpSettings s = variant(name);
                s = s.withSteps(steps);
                System.out.println(row(clip, name, m, s, threshold));
                System.out.flush();
            }
        }
    }

    static String row(DgpCases.Clip clip, String name, Morphology m, DgpSettings s, double threshold) {
        Motion source = clip.motion();
        DistanceRetargeting dgp = DistanceRetargeting.of(s, AngleTransfer.of(RootTranslation.COPY, 1));
        DgpRun run = dgp.run(source, m, i -> { });
        List<ContactKept> contacts = RunReport.contacts(source, run,
                ContactOptions.defaults().withThresholdFraction(threshold));
        double height = source.skeleton().height();
        Skeleton sk = source.skeleton();
        int n = sk.vertexCount();
        int[] part = new int[n]; // 0 arms, 1 legs, 2 rest
        for (int v = 0; v < n; v++) {
            String j = sk.name(v);
            int p = sk.parent(v);
            if (j.equals("LeftShoulder") || j.equals("RightShoulder")) {
                part[v] = 0;
            } else if (j.equals("LHipJoint") || j.equals("RHipJoint")) {
                part[v] = 1;
            } else {
                part[v] = p < 0 ? 2 : part[p];
            }
        }
        double[][] src = split(n, ForwardKinematics.positionsOfAllFrames(source));
        double[][] out = split(n, ForwardKinematics.positionsOfAllFrames(run.output()));
        double[][] tr = split(n, ForwardKinematics.positionsOfAllFrames(run.transfer()));
        int frames = source.frameCount();
        double[] partSrc = new double[3];
        double[] partOut = new double[3];
        int[] partCount = new int[3];
        double[] frameExcess = new double[frames];
        double totalSrc = 0;
        double totalOut = 0;
        boolean[] excluded = new boolean[frames];
        for (String range : System.getProperty("exclude", "").split(",")) {
            if (!range.isBlank()) {
                String[] ab = range.split("-");
                for (int t = Integer.parseInt(ab[0]); t <= Integer.parseInt(ab[1]) && t < frames; t++) {
                    excluded[t] = true;
                }
            }
        }
        for (int t = 1; t + 1 < frames; t++) {
            if (excluded[t]) {
                continue;
            }
            for (int v = 0; v < n; v++) {
                double a = acc(src, t, v);
                double b = acc(out, t, v);
                partSrc[part[v]] += a;
                partOut[part[v]] += b;
                partCount[part[v]]++;
                totalSrc += a;
                totalOut += b;
                frameExcess[t] += b - a;
            }
        }
        double excess = totalOut - totalSrc;
        double[] sorted = frameExcess.clone();
        Arrays.sort(sorted);
        double top = 0;
        for (int i = 0; i < 12 && i < sorted.length; i++) {
            top += sorted[sorted.length - 1 - i];
        }
        double foot = 0;
        for (int v = 0; v < n; v++) {
            String j = sk.name(v);
            int p = sk.parent(v);
            String pj = p < 0 ? "" : sk.name(p);
            boolean isFoot = j.contains("Foot") || j.contains("Toe") || pj.contains("Toe");
            if (!isFoot || part[v] != 1) {
                continue;
            }
            for (int t = 0; t < frames; t++) {
                foot = Math.max(foot, dist(out[t], tr[t], v));
            }
        }
        org.retarget.pipeline.PlantedFeet planted = org.retarget.pipeline.PlantedFeet.of(source, 1);
        double footPlanted = 0;
        for (int t = 0; t < frames; t++) {
            for (int i = 0; i < planted.count(); i++) {
                if (planted.weight(t, i) == 1) {
                    footPlanted = Math.max(footPlanted, dist(out[t], tr[t], planted.vertex(i)));
                }
            }
        }
        if (Boolean.getBoolean("frames")) {
            StringBuilder sb = new StringBuilder("  worst frames:");
            List<Integer> idx = new ArrayList<>();
            for (int t = 0; t < frames; t++) {
                idx.add(t);
            }
            idx.sort((x, y) -> Double.compare(frameExcess[y], frameExcess[x]));
            for (int i = 0; i < 20; i++) {
                sb.append(String.format(Locale.ROOT, " %d(%.3f)", idx.get(i), frameExcess[idx.get(i)] / n));
            }
            System.out.println(sb);
        }
        return String.format(Locale.ROOT, "%-22s %-22s %7.4f %7.4f %6.2f %6.2f %6.2f %6.2f %6.2f %6.2f %6.2f %6.2f %6.2f %6.1f %6.2f %6.2f",
                clip.label(), name, run.summary().residual(), run.summary().transferResidual(),
                totalOut / totalSrc, (partOut[0] - partSrc[0]) / excess, (partOut[1] - partSrc[1]) / excess,
                (partOut[2] - partSrc[2]) / excess, partOut[0] / partSrc[0], partOut[1] / partSrc[1],
                partOut[2] / partSrc[2], top / excess, 100 * RunReport.meanContactError(contacts, false) / height,
                run.summary().meanEvaluations(), 100 * foot / height, 100 * footPlanted / height);
    }

    private static double[][] split(int n, double[] flat) {
        int stride = 3 * n;
        double[][] r = new double[flat.length / stride][];
        for (int t = 0; t < r.length; t++) {
            r[t] = Arrays.copyOfRange(flat, t * stride, (t + 1) * stride);
        }
        return r;
    }

    private static double acc(double[][] x, int t, int v) {
        double s = 0;
        for (int c = 0; c < 3; c++) {
            double a = x[t + 1][3 * v + c] - 2 * x[t][3 * v + c] + x[t - 1][3 * v + c];
            s += a * a;
        }
        return Math.sqrt(s);
    }

    private static double dist(double[] a, double[] b, int v) {
        double s = 0;
        for (int c = 0; c < 3; c++) {
            double d = a[3 * v + c] - b[3 * v + c];
            s += d * d;
        }
        return Math.sqrt(s);
    }
}
