package org.retarget.bench;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.retarget.analysis.ContactOptions;
import org.retarget.bvh.BvhReader;
import org.retarget.pipeline.AngleTransfer;
import org.retarget.pipeline.ContactKept;
import org.retarget.pipeline.DgpRun;
import org.retarget.pipeline.DgpSettings;
import org.retarget.pipeline.DistanceRetargeting;
import org.retarget.pipeline.RootTranslation;
import org.retarget.pipeline.RunReport;
import org.retarget.pipeline.RunSummary;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.MorphologySpec;
import org.retarget.skeleton.Motion;

/** Shared pieces of the dgp experiment programs: clips, the shoulder edit, one run with its figures. */
final class DgpCases {
    static final Path DATA = Path.of("../shared/data/bvh");

    private DgpCases() {
    }

    /** One clip to run on, with a label. */
    record Clip(String label, Motion motion) { }

    /** Figures of one run. */
    record Figures(RunSummary summary, int contacts, double contactErrorDgp, double contactErrorTransfer,
            double height, double cpuSeconds) {

        static String header() {
            return String.format(Locale.ROOT, "%-28s %-30s %8s %8s %7s %7s %7s %7s %8s %8s %8s %8s", "clip", "case",
                    "residual", "transfer", "acc", "accTr", "eval/f", "iter/f", "contacts", "dgp%h", "transf%h",
                    "frames/s");
        }

        String row(String clip, String name) {
            RunSummary s = summary;
            return String.format(Locale.ROOT, "%-28s %-30s %8.5f %8.5f %7.3f %7.3f %7.1f %7.1f %8d %8.2f %8.2f %8.0f",
                    clip, name, s.residual(), s.transferResidual(), s.accelerationRatio(),
                    s.transferAccelerationRatio(), s.meanEvaluations(), s.meanIterations(), contacts,
                    100 * contactErrorDgp / height, 100 * contactErrorTransfer / height,
                    s.frames() / cpuSeconds);
        }
    }

    /** The shared clip, or empty when it is absent. */
    static List<Clip> clips(String... relative) {
        List<Clip> clips = new ArrayList<>();
        for (String r : relative) {
            Path p = r.startsWith("testdata/") ? Path.of(r) : DATA.resolve(r);
            if (Files.isRegularFile(p)) {
                clips.add(new Clip(p.getFileName().toString(), BvhReader.read(p).motion()));
            } else {
                System.out.println("(skipped, not found: " + p + ")");
            }
        }
        return clips;
    }

    /** The clavicles (the bones starting at LeftShoulder and RightShoulder) scaled by {@code factor}. */
    static Morphology shoulders(Motion m, double factor) {
        return Morphology.identity(m.skeleton()).scaled(List.of(new MorphologySpec("LeftShoulder", factor),
                new MorphologySpec("RightShoulder", factor)));
    }

    /** One run with the contacts of the source measured. */
    static Figures run(Motion source, Morphology morphology, DgpSettings settings, RootTranslation root) {
        return run(source, morphology, settings, root, ContactOptions.defaults());
    }

    /** One run with the contacts of the source (detected with {@code contactOptions}) measured. */
    static Figures run(Motion source, Morphology morphology, DgpSettings settings, RootTranslation root,
            ContactOptions contactOptions) {
        DistanceRetargeting dgp = DistanceRetargeting.of(settings, AngleTransfer.of(root, 1));
        long cpu = java.lang.management.ManagementFactory.getThreadMXBean().getCurrentThreadCpuTime();
        DgpRun run = dgp.run(source, morphology, i -> { });
        double cpuSeconds = (java.lang.management.ManagementFactory.getThreadMXBean().getCurrentThreadCpuTime()
                - cpu) / 1e9;
        List<ContactKept> contacts = RunReport.contacts(source, run, contactOptions);
        return new Figures(run.summary(), contacts.size(), RunReport.meanContactError(contacts, false),
                RunReport.meanContactError(contacts, true), source.skeleton().height(), cpuSeconds);
    }
}
