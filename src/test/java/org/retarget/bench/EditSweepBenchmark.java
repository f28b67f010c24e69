package org.retarget.bench;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.function.ToDoubleFunction;
import java.util.stream.Stream;
import org.retarget.bvh.BvhReader;
import org.retarget.dgp.DynDgp;
import org.retarget.dgp.InterFrame;
import org.retarget.pipeline.AngleTransfer;
import org.retarget.pipeline.DgpRun;
import org.retarget.pipeline.DgpSettings;
import org.retarget.pipeline.DistanceRetargeting;
import org.retarget.pipeline.FrameAccelerations;
import org.retarget.pipeline.PlantedFeet;
import org.retarget.pipeline.RootTranslation;
import org.retarget.pipeline.RunSummary;
import org.retarget.skeleton.BodyMap;
import org.retarget.skeleton.ForwardKinematics;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.MorphologySpec;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;

/**
 * dgp against angle transfer over the shared files and the morphology edits of issue 15:
 * {@code scripts/bench EditSweep [--subset] [--contacts] [--frames N] [--edits a,b] [--variant NAME] [--tsv FILE]}.
 *
 * <p>Every shared file the tool reads (and {@code testdata/demo_contact.bvh}), every edit that
 * resolves on it: shoulders 0.7, shoulders 1.3, arms 1.2, legs 0.8 with the root translation scaled,
 * spine 1.2, all 0.9 then shoulders 0.7. {@code --subset}: 22 files from 15 sources; {@code --contacts}:
 * only the files whose source has a pair of the contact measure within 10 % of its height; {@code --frames
 * N}: each clip's first N frames (default: all). {@code --variant}: settings of
 * {@link JitterBenchmark#variant}. Per file and edit, for the output of dgp and of the transfer:
 * <ul>
 * <li>{@code res}: the residual sqrt(Σπ(d − δ)² / Σπδ²) over the frames against the paper's instance
 *     (δ = τ̂/τ · d, Δ = 0.1 × height), whatever the settings solved;</li>
 * <li>{@code torso°}: mean angle between the pelvis → neck direction (the first neck joint, else the
 *     head) and the source's;</li>
 * <li>{@code limbs°}: over the limbs the edit does not touch (left arm, right arm = the bones below the
 *     clavicle; legs = below the thigh joint; torso = the rest: a limb is touched when one of its bones
 *     changes length), the mean angle between each bone's world direction and the source's, and
 *     {@code worst°} the largest per-bone mean;</li>
 * <li>{@code contact%}: mean |distance − source's| in % of height of the two wrists, and of each
 *     fingertip and the head top (else wrist and head), over the frames the source has them within
 *     10 % of its height;</li>
 * <li>{@code slide%}: horizontal travel per frame, in % of height, of the foot vertices the source has
 *     planted ({@link PlantedFeet} weight > ½ on both frames); {@code drift%} the mean distance of those
 *     vertices from their transfer position (dgp only);</li>
 * <li>{@code acc}: mean acceleration over the source's; {@code accPeak}: the largest per-frame mean acceleration
 *     over the larger of the source's and the transfer's at that frame ({@link FrameAccelerations}); {@code ev/f}:
 *     evaluations per frame; {@code contactRatio}: dgp's {@code contact%} over the transfer's, unrounded.</li>
 * </ul>
 * Then per edit and measure: on how many files dgp is better / equal / worse than the transfer (equal:
 * within {@link Measure#equalWithin}), the median and max of both, and of dgp's over transfer's where
 * the transfer's is not 0; and per edit the files whose contact ratio is above {@value #QUARTER} (issue
 * 15's goal), of the unrounded figures. Counts only, no timings.
 */
public final class EditSweepBenchmark {
    private static final double CLOSE = 0.10;

    /** The 22 files of {@code --subset}: short and long clips from 15 sources and rigs. */
    static final List<String> SUBSET = List.of("cmu/01_02_25frames.bvh", "cmu/05_20.bvh", "cmu/12_01.bvh",
            "cmu/13_26_gzcommon.bvh", "cmu/variants/131_01_max.bvh", "other/accad/accad_Male1_B3_Walk.bvh",
            "other/accad/accad_Male1_C03_Run.bvh", "other/lo-th/avatarlab_walk_daz6ch.bvh",
            "other/misc/walk-cycle.bvh", "other/makehuman/mh_walk1.bvh", "other/sfu/zzn_sfu_DanceTurn.bvh",
            "other/lafan1/bvhio_file1_lafan1.bvh", "other/rokoko/animdrawings_rokoko_jesse_dance.bvh",
            "other/perception_neuron/pierreledez_scene_neuron59.bvh", "other/mocopi/mcp_persor_jump.bvh",
            "other/xia/ganimator_Xia-normal.bvh", "other/snu/eunhoj_sample-walk_15joints.bvh",
            "other/ipisoft/javabvhparser_7256.bvh", "other/cmu_daz/threejs_pirouette.bvh",
            "other/brekel/brekel_kinect2_body1.bvh", "other/meta_fair/animdrawings_fair1_dab.bvh",
            "other/trinity_tcd/animdrawings_tcd_NaturalTalking_100.bvh");

    /** One morphology edit of the sweep. */
    record Edit(String label, List<MorphologySpec> specs, RootTranslation root) {
        static Edit of(String label, RootTranslation root, String... specs) {
            return new Edit(label, Arrays.stream(specs).map(MorphologySpec::parse).toList(), root);
        }
    }

    static final List<Edit> EDITS = List.of(Edit.of("shoulders0.7", RootTranslation.COPY, "shoulders=0.7"),
            Edit.of("shoulders1.3", RootTranslation.COPY, "shoulders=1.3"),
            Edit.of("arms1.2", RootTranslation.COPY, "arms=1.2"),
            Edit.of("legs0.8", RootTranslation.SCALE, "legs=0.8"),
            Edit.of("spine1.2", RootTranslation.COPY, "spine=1.2"),
            Edit.of("all0.9+shoulders0.7", RootTranslation.COPY, "all=0.9", "shoulders=0.7"));

    /** One output's figures against the source (NaN where the file has nothing to measure). */
    record Posture(double residual, double torso, double limbs, double worstLimb, double contact, double slide, double drift) { }

    /** One file and edit: dgp's and the transfer's figures. */
    record Row(String file, String edit, RunSummary summary, Posture dgp, Posture transfer, double accPeak) {
        static String header() {
            return "file\tedit\tframes\tres\tresTr\ttorso\ttorsoTr\tlimbs\tworst\tcontact\tcontactTr\tslide\tslideTr"
                    + "\tdrift\tacc\taccTr\tevals\taccPeak\tcontactRatio";
        }

        String line() {
            RunSummary s = summary;
            return String.format(Locale.ROOT, "%s\t%s\t%d\t%.5f\t%.5f\t%.2f\t%.2f\t%.2f\t%.2f\t%.3f\t%.3f\t%.4f\t%.4f"
                    + "\t%.3f\t%.3f\t%.3f\t%.1f\t%.2f\t%.3f", file, edit, s.frames(), dgp.residual, transfer.residual,
                    dgp.torso, transfer.torso, dgp.limbs, dgp.worstLimb, dgp.contact, transfer.contact, dgp.slide,
                    transfer.slide, dgp.drift, s.accelerationRatio(), s.transferAccelerationRatio(), s.meanEvaluations(),
                    accPeak, contactRatio());
        }

        /**
         * dgp's contact error over the transfer's, of the unrounded figures (the columns {@code contact}
         * and {@code contactTr} are rounded to 0.001 % of height); NaN where the transfer's is not above 0.
         */
        double contactRatio() {
            return transfer.contact > 0 ? dgp.contact / transfer.contact : Double.NaN;
        }
    }

    /**
     * A measure of the summary table: dgp's and transfer's value of a row (lower is better), and the
     * difference below which the two count as equal.
     */
    record Measure(String name, ToDoubleFunction<Row> dgp, ToDoubleFunction<Row> transfer, double equalWithin,
            double relativeEqual) {
        /** −1 better, 0 equal, 1 worse, 2 not measured. */
        int compare(Row r) {
            double d = dgp.applyAsDouble(r);
            double t = transfer == null ? Double.NaN : transfer.applyAsDouble(r);
            if (Double.isNaN(d) || Double.isNaN(t)) {
                return 2;
            }
            double tolerance = Math.max(equalWithin, relativeEqual * Math.abs(t));
            return Math.abs(d - t) <= tolerance ? 0 : d < t ? -1 : 1;
        }
    }

    /** Contact errors (% of height) within this of each other count as equal. */
    static final double CONTACT_EQUAL = 0.01;
    /** Issue 15's goal where the edit changes the hands' reach: dgp's contact error at most this share of the transfer's. */
    static final double QUARTER = 0.25;

    static final List<Measure> MEASURES = List.of(
            new Measure("residual", r -> r.dgp.residual, r -> r.transfer.residual, 1e-6, 0.01),
            new Measure("torso°", r -> r.dgp.torso, r -> r.transfer.torso, 0.5, 0),
            new Measure("limbs°", r -> r.dgp.limbs, r -> r.transfer.limbs, 0.5, 0),
            new Measure("worst limb°", r -> r.dgp.worstLimb, r -> r.transfer.worstLimb, 0.5, 0),
            new Measure("contact %h", r -> r.dgp.contact, r -> r.transfer.contact, CONTACT_EQUAL, 0.02),
            new Measure("slide %h/f", r -> r.dgp.slide, r -> r.transfer.slide, 0.002, 0.02),
            new Measure("drift %h", r -> r.dgp.drift, null, 0, 0),
            new Measure("acc ×", r -> r.summary.accelerationRatio(), r -> r.summary.transferAccelerationRatio(),
                    0.01, 0),
            new Measure("acc peak ×", r -> r.accPeak, null, 0, 0),
            new Measure("ev/f", r -> r.summary.meanEvaluations(), null, 0, 0));

    private EditSweepBenchmark() {
    }

    public static void main(String[] args) throws IOException {
        int frames = Integer.MAX_VALUE;
        boolean subset = false;
        boolean contactsOnly = false;
        DgpSettings settings = DgpSettings.defaults();
        List<Edit> edits = EDITS;
        Path tsv = null;
        String only = null;
        for (int i = 0; i < args.length; i++) {
            switch (args[i]) {
                case "--frames" -> frames = Integer.parseInt(args[++i]);
                case "--subset" -> subset = true;
                case "--contacts" -> contactsOnly = true;
                case "--only" -> only = args[++i];
                case "--variant" -> settings = JitterBenchmark.variant(args[++i]);
                case "--tsv" -> tsv = Path.of(args[++i]);
                case "--edits" -> {
                    List<String> names = List.of(args[++i].split(","));
                    List<String> labels = EDITS.stream().map(Edit::label).toList();
                    for (String name : names) {
                        if (!labels.contains(name)) {
                            throw new IllegalArgumentException("--edits: unknown edit '" + name + "'; expected some of "
                                    + String.join(",", labels));
                        }
                    }
                    edits = EDITS.stream().filter(e -> names.contains(e.label())).toList();
                }
                default -> throw new IllegalArgumentException("unknown argument " + args[i]);
            }
        }
        String filter = only;
        List<Path> files = files(subset).stream().filter(p -> filter == null || p.toString().matches(".*(" + filter + ").*"))
                .toList();
        List<Row> rows = new ArrayList<>();
        PrintWriter out = tsv == null ? null : new PrintWriter(Files.newBufferedWriter(tsv));
        System.out.println(Row.header());
        if (out != null) {
            out.println(Row.header());
        }
        int refused = 0;
        for (Path p : files) {
            Motion m;
            try {
                m = BvhReader.read(p).motion();
            } catch (RuntimeException e) {
                System.out.println("# not read: " + p + ": " + e.getMessage());
                refused++;
                continue;
            }
            if (m.frameCount() > frames) {
                m = m.frames(0, frames);
            }
            String name = p.startsWith(DgpCases.DATA) ? DgpCases.DATA.relativize(p).toString() : p.toString();
            if (contactsOnly && !Measurer.hasContacts(m)) {
                continue;
            }
            for (Edit edit : edits) {
                Morphology morph;
                try {
                    morph = Morphology.identity(m.skeleton()).scaled(edit.specs());
                    edit.root().factor(m, morph.target(), m.values(), 1, RootTranslation.translatedJoint(m));
                } catch (RuntimeException e) {
                    System.out.println("# refused: " + name + " " + edit.label() + ": " + e.getMessage());
                    continue;
                }
                Row row;
                try {
                    DgpRun run = DistanceRetargeting.of(settings, AngleTransfer.of(edit.root(), 1)).run(m, morph,
                            done -> { });
                    Measurer measurer = new Measurer(m, morph);
                    row = new Row(name, edit.label(), run.summary(), measurer.of(run.output(), run.transfer()),
                            measurer.of(run.transfer(), run.transfer()),
                            FrameAccelerations.worst(run.output(), m, run.transfer()).ratio());
                } catch (RuntimeException e) {
                    System.out.println("# FAIL: " + name + " " + edit.label() + ": " + e);
                    continue;
                }
                rows.add(row);
                System.out.println(row.line());
                if (out != null) {
                    out.println(row.line());
                    out.flush();
                }
            }
        }
        if (out != null) {
            out.close();
        }
        System.out.println("# files not read: " + refused);
        summarise(rows, edits);
    }

    private static List<Path> files(boolean subset) throws IOException {
        List<Path> files = new ArrayList<>();
        files.add(Path.of("testdata/demo_contact.bvh"));
        if (subset) {
            for (String s : SUBSET) {
                Path p = DgpCases.DATA.resolve(s);
                if (Files.isRegularFile(p)) {
                    files.add(p);
                }
            }
            return files;
        }
        try (Stream<Path> s = Files.walk(DgpCases.DATA)) {
            files.addAll(s.filter(p -> p.toString().endsWith(".bvh")).sorted().toList());
        }
        return files;
    }

    /** Per edit and measure: better / equal / worse and the spread (markdown). */
    static void summarise(List<Row> rows, List<Edit> edits) {
        System.out.println();
        System.out.println("| edit | files | measure | dgp better / equal / worse | dgp median (max) |"
                + " transfer median (max) | dgp/transfer median (max) |");
        System.out.println("|---|---|---|---|---|---|---|");
        for (Edit edit : edits) {
            List<Row> mine = rows.stream().filter(r -> r.edit.equals(edit.label())).toList();
            for (Measure m : MEASURES) {
                int[] count = new int[3];
                List<Double> d = new ArrayList<>();
                List<Double> t = new ArrayList<>();
                List<Double> ratio = new ArrayList<>();
                for (Row r : mine) {
                    int c = m.compare(r);
                    if (c < 2) {
                        count[c + 1]++;
                    }
                    double dv = m.dgp.applyAsDouble(r);
                    if (!Double.isNaN(dv)) {
                        d.add(dv);
                    }
                    if (m.transfer != null) {
                        double tv = m.transfer.applyAsDouble(r);
                        if (!Double.isNaN(tv)) {
                            t.add(tv);
                            if (tv > 0 && !Double.isNaN(dv)) {
                                ratio.add(dv / tv);
                            }
                        }
                    }
                }
                System.out.printf(Locale.ROOT, "| %s | %d | %s | %s | %s | %s | %s |%n", edit.label(), mine.size(),
                        m.name, m.transfer == null ? "" : count[0] + " / " + count[1] + " / " + count[2], spread(d),
                        m.transfer == null ? "" : spread(t), m.transfer == null ? "" : spread(ratio));
            }
        }
        System.out.println();
        // issue 15 asks the ¼ where the edit changes the hands' reach (arms, shoulders); other edits are listed too
        System.out.println("| edit | contact ratio ≤ ¼ | above ¼: file ratio (transfer's contact error, % of height) |");
        System.out.println("|---|---|---|");
        for (Edit edit : edits) {
            List<Row> measured = rows.stream().filter(r -> r.edit.equals(edit.label()) && !Double.isNaN(r.contactRatio()))
                    .toList();
            if (measured.isEmpty()) {
                continue;
            }
            List<String> above = measured.stream().filter(r -> r.contactRatio() > QUARTER)
                    .map(r -> String.format(Locale.ROOT, "%s %.3f (%.3g%s)", r.file, r.contactRatio(), r.transfer.contact,
                            r.transfer.contact < CONTACT_EQUAL ? ", below the equal tolerance" : ""))
                    .toList();
            System.out.printf(Locale.ROOT, "| %s | %d of %d | %s |%n", edit.label(), measured.size() - above.size(),
                    measured.size(), above.isEmpty() ? "–" : String.join("; ", above));
        }
    }

    private static String spread(List<Double> values) {
        if (values.isEmpty()) {
            return "–";
        }
        double[] v = values.stream().mapToDouble(Double::doubleValue).sorted().toArray();
        int n = v.length;
        double median = n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
        return String.format(Locale.ROOT, "%.4g (%.4g)", median, v[n - 1]);
    }

    /** The figures of an output of one source and morphology (see the class comment). */
    static final class Measurer {
        private final Motion source;
        private final Skeleton skeleton;
        private final int pelvis;
        private final int neck;
        private final int[][] closePairs;
        /** Bones (lower vertices) of the limbs the edit leaves unchanged. */
        private final int[] untouched;
        private final PlantedFeet feet;
        private final double height;
        /** The paper's instance (τ̂/τ, Δ = 0.1 × height): the residual of any output against it. */
        private final DynDgp paper;

        Measurer(Motion source, Morphology morphology) {
            int bodyRoot = RootTranslation.translatedJoint(source);
            this.paper = DynDgp.of(source.skeleton(), morphology.target(), bodyRoot, 0.1 * source.skeleton().height(),
                    InterFrame.POSITION, Double.POSITIVE_INFINITY);
            this.source = source;
            this.skeleton = source.skeleton();
            this.height = skeleton.height();
            BodyMap body = BodyMap.of(skeleton);
            this.pelvis = body.pelvis();
            this.neck = body.neck().isEmpty() ? body.head() : body.neck().get(0);
            this.closePairs = closePairs(body);
            this.untouched = untouchedBones(body, morphology, bodyRoot);
            this.feet = PlantedFeet.of(source, 1);
        }

        /** Whether the source has one of the contact measure's pairs within 10 % of its height on some frame. */
        static boolean hasContacts(Motion source) {
            Skeleton s = source.skeleton();
            int[][] pairs = closePairs(BodyMap.of(s));
            ForwardKinematics fk = new ForwardKinematics(s);
            double[] row = new double[s.channelCount()];
            for (int f = 0; f < source.frameCount(); f++) {
                double[] x = fk.compute(source.copyFrame(f, row)).positions();
                for (int[] p : pairs) {
                    if (ForwardKinematics.distance(x, p[0], p[1]) < CLOSE * s.height()) {
                        return true;
                    }
                }
            }
            return false;
        }

        /** The wrists' pair and each fingertip (else wrist) with the head top (else head): {@link BodyMap#handContactPairs}. */
        static int[][] closePairs(BodyMap body) {
            return body.handContactPairs();
        }

        /**
         * The bones of the limbs (arms, legs, torso) none of whose bones the morphology changes; not the
         * link from a still {@code joint_Root} to the translated {@code bodyRoot} below it, nor any
         * above it (a translation, not a bone).
         */
        private static int[] untouchedBones(BodyMap body, Morphology morphology, int bodyRoot) {
            Skeleton s = body.skeleton();
            int n = s.vertexCount();
            // limb of each bone: 0 torso, 1 + i arm i, 1 + arms + i leg i
            int[] limb = new int[n];
            List<Integer> tops = new ArrayList<>();
            for (BodyMap.Arm a : body.arms()) {
                tops.add(a.clavicle() >= 0 ? a.clavicle() : a.upperArm());
            }
            for (BodyMap.Leg l : body.legs()) {
                tops.add(l.thigh());
            }
            int limbs = 1 + tops.size();
            for (int v = 0; v < n; v++) {
                for (int i = 0; i < tops.size(); i++) {
                    int top = tops.get(i);
                    if (top >= 0 && v != top && body.isAncestor(top, v)) {
                        limb[v] = 1 + i;
                    }
                }
            }
            boolean[] touched = new boolean[limbs];
            for (int v = 0; v < n; v++) {
                if (s.parent(v) >= 0 && morphology.factor(v) != 1) {
                    touched[limb[v]] = true;
                }
            }
            return java.util.stream.IntStream.range(0, n)
                    .filter(v -> s.parent(v) >= 0 && !touched[limb[v]] && s.boneLength(v) > 1e-3 * s.height()
                            && v != bodyRoot && !s.tree().isAncestor(v, bodyRoot))
                    .toArray();
        }

        Posture of(Motion output, Motion transfer) {
            Skeleton t = output.skeleton();
            ForwardKinematics sf = new ForwardKinematics(skeleton);
            ForwardKinematics of = new ForwardKinematics(t);
            ForwardKinematics tf = new ForwardKinematics(t);
            double[] row = new double[skeleton.channelCount()];
            double torso = 0;
            int torsoCount = 0;
            double[] perBone = new double[untouched.length];
            double contact = 0;
            int contactCount = 0;
            double slide = 0;
            double drift = 0;
            int slideCount = 0;
            int driftCount = 0;
            int n = skeleton.vertexCount();
            double[] previous = new double[3 * n];
            double[] previousSource = new double[3 * n];
            double[] sums = new double[3];
            double numerator = 0;
            double denominator = 0;
            for (int f = 0; f < source.frameCount(); f++) {
                double[] xs = sf.compute(source.copyFrame(f, row)).positions();
                double[] xo = of.compute(output.copyFrame(f, row)).positions();
                double[] xt = tf.compute(transfer.copyFrame(f, row)).positions();
                paper.pairSums(f == 0 ? xs : previousSource, xs, xo, xt, sums);
                numerator += sums[1];
                denominator += sums[0];
                System.arraycopy(xs, 0, previousSource, 0, previousSource.length);
                if (pelvis >= 0 && neck >= 0) {
                    double a = angle(xs, xo, pelvis, neck);
                    if (!Double.isNaN(a)) {
                        torso += a;
                        torsoCount++;
                    }
                }
                for (int k = 0; k < untouched.length; k++) {
                    double a = angle(xs, xo, skeleton.parent(untouched[k]), untouched[k]);
                    perBone[k] += Double.isNaN(a) ? 0 : a;
                }
                for (int[] p : closePairs) {
                    double ds = ForwardKinematics.distance(xs, p[0], p[1]);
                    if (ds < CLOSE * height) {
                        contact += Math.abs(ForwardKinematics.distance(xo, p[0], p[1]) - ds);
                        contactCount++;
                    }
                }
                for (int i = 0; i < feet.count(); i++) {
                    int v = 3 * feet.vertex(i);
                    if (feet.weight(f, i) > 0.5) {
                        drift += Math.sqrt(square(xo[v] - xt[v]) + square(xo[v + 1] - xt[v + 1])
                                + square(xo[v + 2] - xt[v + 2]));
                        driftCount++;
                        if (f > 0 && feet.weight(f - 1, i) > 0.5) {
                            slide += Math.sqrt(square(xo[v] - previous[v]) + square(xo[v + 2] - previous[v + 2]));
                            slideCount++;
                        }
                    }
                }
                System.arraycopy(xo, 0, previous, 0, previous.length);
            }
            double limbs = Double.NaN;
            double worst = Double.NaN;
            if (untouched.length > 0 && source.frameCount() > 0) {
                limbs = 0;
                worst = 0;
                for (double b : perBone) {
                    double mean = b / source.frameCount();
                    limbs += mean / untouched.length;
                    worst = Math.max(worst, mean);
                }
            }
            return new Posture(denominator > 0 ? Math.sqrt(numerator / denominator) : 0, torsoCount == 0 ? Double.NaN : torso / torsoCount, limbs, worst,
                    contactCount == 0 ? Double.NaN : 100 * contact / contactCount / height,
                    slideCount == 0 ? Double.NaN : 100 * slide / slideCount / height,
                    driftCount == 0 ? Double.NaN : 100 * drift / driftCount / height);
        }

        private static double square(double x) {
            return x * x;
        }

        /** Degrees between a → b in {@code x} and in {@code y}; NaN for a zero vector. */
        private static double angle(double[] x, double[] y, int a, int b) {
            return Math.toDegrees(Math.acos(Math.max(-1, Math.min(1, CrossRigBenchmark.cosine(x, a, b, y, a, b)))));
        }
    }
}
