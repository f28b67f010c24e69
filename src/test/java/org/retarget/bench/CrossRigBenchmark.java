package org.retarget.bench;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.retarget.bvh.BvhReader;
import org.retarget.pipeline.AngleTransfer;
import org.retarget.pipeline.DgpRun;
import org.retarget.pipeline.DgpSettings;
import org.retarget.pipeline.DistanceRetargeting;
import org.retarget.pipeline.PlantedFeet;
import org.retarget.pipeline.RootTranslation;
import org.retarget.skeleton.BodyMap;
import org.retarget.skeleton.Correspondence;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.MorphologySpec;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * Quality of retargeting across rigs on real pairs of different rigs, dgp against the cross-rig
 * transfer (issue 10): {@code scripts/bench CrossRig [--frames N] [CLIP CHARACTER]...}.
 *
 * <p>Per pair and method, all figures of the output against the source, distances in % of the
 * source's size (the output's divided by {@link Correspondence#sizeRatio()}):
 * <ul>
 * <li>{@code dir°}: mean angle between the world directions of the main bones (the reduced edges
 *     between the landmarks pelvis, chest, head, clavicle, upper arm, forearm, hand, thigh, shin,
 *     foot, toe) in the source and in the output, over bones and frames;</li>
 * <li>{@code hand-hand}, {@code hand-head}: mean |distance − source's| of the two wrists, and of each
 *     fingertip and the top of the head (where both rigs pair them; else wrist and head joint), over
 *     the frames where the source has them within 10 % of its height;</li>
 * <li>{@code foot z}, {@code slide}: over the frames where a source foot is planted
 *     ({@link PlantedFeet}), the mean |height above the floor − source's| and the mean horizontal
 *     travel per frame of the output's foot;</li>
 * <li>{@code acc}: mean joint acceleration over the source's; {@code residual} and {@code ev/f}
 *     (evaluations per frame) from the dgp run, {@code same-rig ev/f} from the same clip onto its own
 *     rig with shoulders 0.7.</li>
 * </ul>
 * Also the round trip A → B → A of the first pair: positions back on A against the original.
 */
public final class CrossRigBenchmark {
    private static final Path DATA = Path.of("../shared/data/bvh");
    private static final double CLOSE = 0.10;
    /** The dgp settings of the runs: the defaults, or with {@code --foot-weight W}, {@code --smooth S}. */
    private static DgpSettings settings = DgpSettings.defaults();

    private CrossRigBenchmark() {
    }

    public static void main(String[] args) {
        int frames = 600;
        List<String[]> pairs = new ArrayList<>();
        for (int i = 0; i < args.length; i++) {
            if (args[i].equals("--frames")) {
                frames = Integer.parseInt(args[++i]);
            } else if (args[i].equals("--smooth")) {
                settings = settings.withSmoothingFrames(Double.parseDouble(args[++i]));
            } else if (args[i].equals("--foot-weight")) {
                settings = settings.withFootWeight(Double.parseDouble(args[++i]));
            } else {
                pairs.add(new String[] {args[i], args[++i]});
            }
        }
        if (pairs.isEmpty()) {
            String demo = "testdata/demo_contact.bvh";
            for (String rig : List.of("other/rokoko/animdrawings_rokoko_jesse_dance.bvh",
                    "other/lafan1/bvhio_file1_lafan1.bvh", "other/perception_neuron/pierreledez_scene_neuron59.bvh",
                    "other/daz/bvhfilesjl_DAZ3D_genesis_1frame.bvh", "other/reallusion_cc/iclone_cmu_002_01.bvh",
                    "other/mocopi/mcp_persor_jump.bvh", "other/makehuman/mh_walk1.bvh")) {
                pairs.add(new String[] {demo, DATA.resolve(rig).toString()});
            }
            pairs.add(new String[] {DATA.resolve("cmu/05_20.bvh").toString(),
                DATA.resolve("other/rokoko/animdrawings_rokoko_jesse_dance.bvh").toString()});
            pairs.add(new String[] {DATA.resolve("cmu/13_26_gzcommon.bvh").toString(),
                DATA.resolve("other/lafan1/bvhio_file1_lafan1.bvh").toString()});
            pairs.add(new String[] {DATA.resolve("other/rokoko/animdrawings_rokoko_jesse_dance.bvh").toString(),
                DATA.resolve("cmu/01_03.bvh").toString()});
            pairs.add(new String[] {DATA.resolve("other/lafan1/bvhio_file1_lafan1.bvh").toString(),
                DATA.resolve("cmu/01_03.bvh").toString()});
        }
        System.out.println("| clip → character | arms | method | dir° | hand-hand % | hand-head % | foot z % | slide %/f"
                + " | acc | residual | ev/f | same-rig ev/f |");
        System.out.println("|---|---|---|---|---|---|---|---|---|---|---|---|");
        for (String[] p : pairs) {
            run(Path.of(p[0]), Path.of(p[1]), frames);
        }
        String[] first = pairs.get(0);
        roundTrip(Path.of(first[0]), Path.of(first[1]), frames);
    }

    private static void run(Path clipFile, Path rigFile, int frames) {
        if (!Files.isRegularFile(clipFile) || !Files.isRegularFile(rigFile)) {
            System.out.println("| " + clipFile + " → " + rigFile + " | skipped: file absent |");
            return;
        }
        Motion clip = firstFrames(BvhReader.read(clipFile).motion(), frames);
        Skeleton rig = BvhReader.readSkeleton(rigFile);
        Correspondence map = Correspondence.automatic(clip.skeleton(), rig);
        String label = name(clipFile) + " → " + name(rigFile);
        if (!map.unmappedCore().isEmpty()) {
            System.out.println("| " + label + " | | refused: " + map.unmappedCore() + " |");
            return;
        }
        AngleTransfer transfer = AngleTransfer.of(RootTranslation.COPY, 1);
        Morphology onto = Morphology.onto(map);
        DistanceRetargeting dgp = DistanceRetargeting.of(settings, transfer);
        DgpRun run = dgp.run(clip, onto, done -> { });
        DgpRun sameRig = dgp.run(clip, Morphology.identity(clip.skeleton())
                .scaled(List.of(MorphologySpec.parse("shoulders=0.7"))), done -> { });
        Figures t = Figures.of(clip, run.transfer(), map);
        Figures d = Figures.of(clip, run.output(), map);
        System.out.printf(Locale.ROOT, "| %s | %.2f | transfer | %.1f | %s | %s | %.2f | %.3f | %.2f× | %.4f | | |%n",
                label, armProportion(rig) / armProportion(clip.skeleton()),
                t.direction, percent(t.handHand), percent(t.handHead), t.footHeight, t.slide,
                run.summary().transferAccelerationRatio(), run.summary().transferResidual());
        System.out.printf(Locale.ROOT, "| | | dgp | %.1f | %s | %s | %.2f | %.3f | %.2f× | %.4f | %.1f | %.1f |%n",
                d.direction, percent(d.handHand), percent(d.handHead), d.footHeight, d.slide,
                run.summary().accelerationRatio(), run.summary().residual(), run.summary().meanEvaluations(),
                sameRig.summary().meanEvaluations());
    }

    /**
     * The arms' length against the legs': Σ of the tree paths clavicle (or upper arm) → hand over Σ
     * pelvis → foot; the {@code arms} column is the character's over the clip's (1: same proportions).
     */
    static double armProportion(Skeleton s) {
        Map<String, Integer> lm = BodyMap.of(s).landmarks();
        double arms = 0;
        double legs = 0;
        for (String side : List.of("left-", "right-")) {
            int top = lm.get(side + "clavicle") >= 0 ? lm.get(side + "clavicle") : lm.get(side + "upper-arm");
            int hand = lm.get(side + "hand");
            if (top >= 0 && hand >= 0) {
                arms += s.pathLengthDown(top, hand);
            }
            if (lm.get("pelvis") >= 0 && lm.get(side + "foot") >= 0) {
                legs += s.pathLengthDown(lm.get("pelvis"), lm.get(side + "foot"));
            }
        }
        return legs > 0 ? arms / legs : Double.NaN;
    }

    private static void roundTrip(Path clipFile, Path rigFile, int frames) {
        if (!Files.isRegularFile(clipFile) || !Files.isRegularFile(rigFile)) {
            return;
        }
        Motion clip = firstFrames(BvhReader.read(clipFile).motion(), frames);
        Skeleton rig = BvhReader.readSkeleton(rigFile);
        DistanceRetargeting dgp = DistanceRetargeting.of(DgpSettings.defaults(), AngleTransfer.of(RootTranslation.COPY, 1));
        AngleTransfer transfer = AngleTransfer.of(RootTranslation.COPY, 1);
        Correspondence there = Correspondence.automatic(clip.skeleton(), rig);
        for (String method : List.of("transfer", "dgp")) {
            Motion onB = method.equals("dgp") ? dgp.run(clip, Morphology.onto(there), done -> { }).output()
                    : transfer.transfer(clip, Morphology.onto(there));
            Correspondence back = Correspondence.automatic(rig, clip.skeleton());
            Motion onA = method.equals("dgp") ? dgp.run(onB, Morphology.onto(back), done -> { }).output()
                    : transfer.transfer(onB, Morphology.onto(back));
            double[] a = ForwardKinematics.positionsOfAllFrames(clip);
            double[] b = ForwardKinematics.positionsOfAllFrames(onA);
            double h = clip.skeleton().height();
            double sum = 0;
            double worst = 0;
            int count = 0;
            int n = clip.skeleton().vertexCount();
            for (int f = 0; f < clip.frameCount(); f++) {
                for (int v = 0; v < n; v++) {
                    int i = 3 * (f * n + v);
                    double dx = a[i] - b[i];
                    double dy = a[i + 1] - b[i + 1];
                    double dz = a[i + 2] - b[i + 2];
                    double e = Math.sqrt(dx * dx + dy * dy + dz * dz);
                    sum += e;
                    worst = Math.max(worst, e);
                    count++;
                }
            }
            System.out.printf(Locale.ROOT, "round trip %s → %s → back, %s: mean %.2f %% of height, max %.2f %%%n",
                    name(clipFile), name(rigFile), method, 100 * sum / count / h, 100 * worst / h);
        }
    }

    private static String percent(double v) {
        return Double.isNaN(v) ? "–" : String.format(Locale.ROOT, "%.2f", v);
    }

    private static String name(Path p) {
        String s = p.getFileName().toString();
        return s.endsWith(".bvh") ? s.substring(0, s.length() - 4) : s;
    }

    /** cos of the angle between a → b in {@code x} and c → d in {@code y}; NaN for a zero vector. */
    static double cosine(double[] x, int a, int b, double[] y, int c, int d) {
        double ux = x[3 * b] - x[3 * a];
        double uy = x[3 * b + 1] - x[3 * a + 1];
        double uz = x[3 * b + 2] - x[3 * a + 2];
        double vx = y[3 * d] - y[3 * c];
        double vy = y[3 * d + 1] - y[3 * c + 1];
        double vz = y[3 * d + 2] - y[3 * c + 2];
        double nu = Math.sqrt(ux * ux + uy * uy + uz * uz);
        double nv = Math.sqrt(vx * vx + vy * vy + vz * vz);
        return nu == 0 || nv == 0 ? Double.NaN : (ux * vx + uy * vy + uz * vz) / (nu * nv);
    }

    static Motion firstFrames(Motion m, int frames) {
        return m.frameCount() <= frames ? m : m.frames(0, frames);
    }

    /** The figures of one output against the source (see the class comment). */
    private record Figures(double direction, double handHand, double handHead, double footHeight, double slide) {

        static Figures of(Motion source, Motion out, Correspondence map) {
            Skeleton s = source.skeleton();
            Skeleton t = out.skeleton();
            double ratio = map.sizeRatio();
            double size = s.height();
            Map<String, Integer> lm = BodyMap.of(s).landmarks();
            List<int[]> bones = mainBones(lm, map);
            int handL = mapped(lm, map, "left-hand");
            int handR = mapped(lm, map, "right-hand");
            // hand–head: the fingertips and the top of the head where both rigs pair them (the demo's
            // hands touch the head top), else the wrists and the head joint
            boolean tips = mapped(lm, map, "head-top") >= 0 && mapped(lm, map, "left-hand-tip") >= 0
                    && mapped(lm, map, "right-hand-tip") >= 0;
            String headName = tips ? "head-top" : "head";
            String leftName = tips ? "left-hand-tip" : "left-hand";
            String rightName = tips ? "right-hand-tip" : "right-hand";
            int head = mapped(lm, map, headName);
            int tipL = mapped(lm, map, leftName);
            int tipR = mapped(lm, map, rightName);
            PlantedFeet feet = PlantedFeet.of(source, 1);
            ForwardKinematics sf = new ForwardKinematics(s);
            ForwardKinematics of = new ForwardKinematics(t);
            double[] sr = new double[s.channelCount()];
            double[] or = new double[t.channelCount()];
            double angle = 0;
            long angles = 0;
            double[] contact = new double[4];
            double footSum = 0;
            double slideSum = 0;
            long footCount = 0;
            long slideCount = 0;
            double[] previousFoot = new double[3 * feet.count()];
            double[] perBone = new double[bones.size()];
            for (int f = 0; f < source.frameCount(); f++) {
                double[] xs = sf.compute(source.copyFrame(f, sr)).positions();
                double[] xo = of.compute(out.copyFrame(f, or)).positions();
                for (int k = 0; k < bones.size(); k++) {
                    int[] b = bones.get(k);
                    double c = cosine(xs, b[0], b[1], xo, b[2], b[3]);
                    if (!Double.isNaN(c)) {
                        double degrees = Math.toDegrees(Math.acos(Math.max(-1, Math.min(1, c))));
                        angle += degrees;
                        perBone[k] += degrees;
                        angles++;
                    }
                }
                if (handL >= 0 && handR >= 0) {
                    closeness(xs, xo, lm.get("left-hand"), lm.get("right-hand"), handL, handR, ratio, size, contact, 0);
                }
                if (head >= 0) {
                    if (tipL >= 0) {
                        closeness(xs, xo, lm.get(leftName), lm.get(headName), tipL, head, ratio, size, contact, 2);
                    }
                    if (tipR >= 0) {
                        closeness(xs, xo, lm.get(rightName), lm.get(headName), tipR, head, ratio, size, contact, 2);
                    }
                }
                for (int i = 0; i < feet.count(); i++) {
                    int tv = map.targetOf(feet.vertex(i));
                    if (tv < 0) {
                        continue;
                    }
                    if (feet.weight(f, i) > 0.5) {
                        footSum += Math.abs(xo[3 * tv + 1] / ratio - xs[3 * feet.vertex(i) + 1]);
                        footCount++;
                        if (f > 0 && feet.weight(f - 1, i) > 0.5) {
                            double dx = xo[3 * tv] - previousFoot[3 * i];
                            double dz = xo[3 * tv + 2] - previousFoot[3 * i + 2];
                            slideSum += Math.sqrt(dx * dx + dz * dz) / ratio;
                            slideCount++;
                        }
                    }
                    System.arraycopy(xo, 3 * tv, previousFoot, 3 * i, 3);
                }
            }
            if (System.getenv("CROSSRIG_BONES") != null) {
                for (int k = 0; k < bones.size(); k++) {
                    System.out.printf(Locale.ROOT, "    %s→%s %.1f°%n", s.name(bones.get(k)[0]), s.name(bones.get(k)[1]),
                            perBone[k] / source.frameCount());
                }
            }
            return new Figures(angles == 0 ? Double.NaN : angle / angles,
                    contact[1] == 0 ? Double.NaN : 100 * contact[0] / contact[1] / size,
                    contact[3] == 0 ? Double.NaN : 100 * contact[2] / contact[3] / size,
                    footCount == 0 ? Double.NaN : 100 * footSum / footCount / size,
                    slideCount == 0 ? Double.NaN : 100 * slideSum / slideCount / size);
        }

        private static void closeness(double[] xs, double[] xo, int sa, int sb, int ta, int tb, double ratio,
                double size, double[] acc, int slot) {
            double ds = ForwardKinematics.distance(xs, sa, sb);
            if (ds < CLOSE * size) {
                acc[slot] += Math.abs(ForwardKinematics.distance(xo, ta, tb) / ratio - ds);
                acc[slot + 1]++;
            }
        }

        private static int mapped(Map<String, Integer> lm, Correspondence map, String name) {
            int v = lm.get(name);
            return v < 0 ? -1 : map.targetOf(v);
        }

        /** Source and target vertices of consecutive landmark pairs both rigs have: {s0, s1, t0, t1}. */
        private static List<int[]> mainBones(Map<String, Integer> lm, Correspondence map) {
            List<List<String>> chains = new ArrayList<>();
            chains.add(List.of("pelvis", "chest", "head"));
            for (String side : List.of("left-", "right-")) {
                chains.add(List.of(side + "clavicle", side + "upper-arm", side + "forearm", side + "hand"));
                chains.add(List.of(side + "thigh", side + "shin", side + "foot", side + "toe"));
            }
            List<int[]> bones = new ArrayList<>();
            for (List<String> chain : chains) {
                for (int i = 0; i + 1 < chain.size(); i++) {
                    int a = lm.get(chain.get(i));
                    int b = lm.get(chain.get(i + 1));
                    if (a >= 0 && b >= 0 && map.targetOf(a) >= 0 && map.targetOf(b) >= 0) {
                        bones.add(new int[] {a, b, map.targetOf(a), map.targetOf(b)});
                    }
                }
            }
            return bones;
        }


    }
}
