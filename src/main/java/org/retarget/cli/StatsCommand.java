package org.retarget.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.Callable;
import java.util.stream.Stream;
import org.retarget.analysis.AngleDatabase;
import org.retarget.analysis.AngleHistogram;
import org.retarget.analysis.DatabaseSampler;
import org.retarget.analysis.JointStatistics;
import org.retarget.analysis.PaperFigures;
import org.retarget.analysis.SamplingOptions;
import org.retarget.analysis.plot.HeatMapPlotter;
import org.retarget.bvh.BvhFormatException;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.PositionReading;
import org.retarget.pipeline.BvhLibrary;
import org.retarget.pipeline.Progress;
import org.retarget.skeleton.Motion;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code retarget stats IN... -o OUTDIR}: (ζ, ω) heat maps of a motion database (Section V). */
@Command(name = "stats", header = "Builds a database of joint-angle histograms from a library of BVH files.", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        sortOptions = false, usageHelpWidth = 100,
        description = {"Draws a random sample of the frames of every BVH file under the inputs (folders searched "
            + "recursively; skeletons may differ, joints pool by name) and writes, per joint with vector-torsion "
            + "angles, the 2D histogram of (zeta, omega) as CSV and as a PNG heat map, an overview figure of "
            + "Head, Hand, Leg and Foot like the paper's Figs. 6-7, and summary.csv with each joint's sample size, "
            + "coverage (fraction of non-empty bins) and stability (total-variation distance between repeats). "
            + "Unreadable files are reported and skipped.", ""},
        footerHeading = "%nOutput in OUTDIR:%n",
        footer = {"  database.json, summary.csv, histograms/JOINT.csv, heatmaps/JOINT.png,",
            "  overview-Head-Hand-Leg-Foot.png, fig6-Head-Hand.png, fig7-Leg-Foot.png",
            "  (run again into the same OUTDIR, they replace the earlier run's; its leftover histograms,",
            "  heat maps and figures are deleted)",
            "%nExample:%n  retarget stats ../shared/data/bvh/cmu -o stats-cmu --sample 0.01 --repeat 5 --seed 1"})
public final class StatsCommand implements Callable<Integer> {
    /** The overview figures in OUTDIR, like the paper's Figs. 6-7. */
    private static final List<String> FIGURES = List.of("overview-Head-Hand-Leg-Foot.png", "fig6-Head-Hand.png",
            "fig7-Leg-Foot.png");

    @Parameters(arity = "1..*", paramLabel = "IN", description = "BVH files and folders.")
    List<Path> inputs;

    @Option(names = {"-o", "--output"}, paramLabel = "OUTDIR", required = true, description = "Output folder (created). e.g. -o out/stats")
    Path output;

    @Option(names = "--sample", paramLabel = "P", defaultValue = "0.01",
            description = "Probability with which each frame is drawn (default: ${DEFAULT-VALUE}, the paper's 1%%). e.g. --sample 0.2")
    double sample;

    @Option(names = "--repeat", paramLabel = "K", defaultValue = "5",
            description = "Independent samples; the first is the database, all measure stability (default: ${DEFAULT-VALUE}). e.g. --repeat 3")
    int repeat;

    @Option(names = "--seed", paramLabel = "S", defaultValue = "1", description = "Random seed (default: ${DEFAULT-VALUE}). e.g. --seed 7")
    long seed;

    @Option(names = "--bin", paramLabel = "DEGREES", defaultValue = "2",
            description = "Bin size in degrees, dividing 180 (default: ${DEFAULT-VALUE}). e.g. --bin 5")
    double bin;

    @Option(names = "--ancestors", paramLabel = "RULE", defaultValue = "skip-zero-length",
            description = "skip-zero-length (default) or literal; see 'retarget represent --help'. e.g. --ancestors literal")
    String ancestors;

    @Option(names = "--group", paramLabel = "HOW", defaultValue = "name",
            description = "name: pool joints by exact name (default); normalised: by side and normalised name, "
                + "so mixamorig:LeftHand, lHand, CC_Base_L_Hand and LeftHand pool as 'left hand'. e.g. --group normalised")
    String group;

    @Option(names = "--min-samples", paramLabel = "N", defaultValue = "1",
            description = "Draw a heat map only for joints with at least N samples (default: ${DEFAULT-VALUE}). e.g. --min-samples 100")
    long minSamples;

    @Option(names = "--no-png", description = "Write the CSV files only.")
    boolean noPng;

    @Mixin
    PositionChannelsOption positionChannels;

    @Mixin
    VerboseOption verbose;

    @Mixin
    QuietOption quietOption;

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        System.setProperty("java.awt.headless", "true");
        org.retarget.analysis.JointGrouping grouping;
        try {
            grouping = org.retarget.analysis.JointGrouping.fromOptionName(group);
        } catch (IllegalArgumentException e) {
            throw new UserError(ExitCode.USAGE, "--group: " + e.getMessage());
        }
        if (minSamples < 0) {
            throw new UserError(ExitCode.USAGE, "--min-samples must be >= 0, was " + minSamples);
        }
        if (!(sample > 0 && sample <= 1)) {
            throw new UserError(ExitCode.USAGE, "--sample must be in (0, 1], was " + sample);
        }
        Arguments.atLeast("--repeat", repeat, 1);
        try {
            AngleHistogram.rowsFor(bin);
        } catch (IllegalArgumentException e) {
            throw new UserError(ExitCode.USAGE, "--bin: " + e.getMessage());
        }
        SamplingOptions options;
        try {
            options = new SamplingOptions(sample, repeat, seed, bin, RepresentCommand.parseRule(ancestors), grouping);
        } catch (IllegalArgumentException e) {
            throw new UserError(ExitCode.USAGE, e.getMessage());
        }
        Outputs.refuseDash("--output", output);
        if (Files.exists(output) && !Files.isDirectory(output)) {
            throw new UserError(ExitCode.USAGE, "--output " + output + " is a file; expected a folder");
        }
        long start = System.nanoTime();
        List<BvhLibrary.Entry> files;
        try {
            files = BvhLibrary.under(inputs);
        } catch (IOException e) {
            throw new UserError(ExitCode.IO_ERROR, e.getMessage(), e);
        }
        if (files.isEmpty()) {
            throw new UserError(ExitCode.USAGE, "no .bvh files under "
                    + String.join(", ", inputs.stream().map(Path::toString).toList()));
        }
        PrintWriter err = spec.commandLine().getErr();
        PrintWriter out = spec.commandLine().getOut();
        long totalBytes = 0;
        for (BvhLibrary.Entry f : files) {
            totalBytes += Files.size(f.file());
        }
        DatabaseSampler sampler = DatabaseSampler.with(options);
        int skipped = 0;
        long done = 0;
        try (Progress.Tracker bar = ConsoleProgress.of(spec, quietOption.quiet, " MB", 1_000_000).start("stats",
                totalBytes)) {
            for (BvhLibrary.Entry f : files) {
                Optional<String> failure = sampleOne(sampler, f, positionChannels.reading);
                if (failure.isPresent()) {
                    skipped++;
                    err.println("retarget: warning: " + failure.get() + "; skipped");
                    err.flush();
                }
                done += Files.size(f.file());
                bar.stepTo(done);
            }
        }
        AngleDatabase db = sampler.database();
        if (db.files() == 0) {
            throw new UserError(ExitCode.BAD_INPUT, "none of the " + files.size() + " files could be read");
        }
        boolean earlierRun = Files.isRegularFile(output.resolve("database.json"));
        db.write(output);
        double sampleSeconds = (System.nanoTime() - start) / 1e9;
        Set<Path> pictures = noPng ? Set.of() : writePictures(db);
        int stale = 0;
        if (earlierRun) {
            Set<Path> histograms = new HashSet<>();
            for (String stem : db.fileStems().values()) {
                histograms.add(output.resolve("histograms").resolve(stem + ".csv"));
            }
            stale = removeStale(output.resolve("histograms"), ".csv", histograms)
                    + removeStale(output.resolve("heatmaps"), ".png", pictures);
            for (String figure : FIGURES) {
                if (!pictures.contains(output.resolve(figure)) && Files.deleteIfExists(output.resolve(figure))) {
                    stale++;
                }
            }
        }
        double seconds = (System.nanoTime() - start) / 1e9;
        if (!quietOption.quiet) {
            printSummary(out, db);
            out.printf(Locale.ROOT, "%d files read, %d skipped; %,d frames, %,d drawn (repeat 1); %d joints;"
                    + " %d pictures; %.1f s (%.1f s sampling, %.1f s pictures)%s%n", db.files(), skipped,
                    db.frames(), db.sampledFrames(0), db.joints().size(), pictures.size(), seconds, sampleSeconds,
                    seconds - sampleSeconds, stale == 0 ? "" : "; " + stale + " files of an earlier run removed");
            out.flush();
            err.printf("retarget: wrote %s%n", output);
        }
        return ExitCode.OK.code();
    }

    /** Reads and samples one file; the reason when it cannot be read (the rest go on). */
    private static Optional<String> sampleOne(DatabaseSampler sampler, BvhLibrary.Entry f,
            PositionReading reading) {
        Motion motion;
        try {
            motion = BvhReader.read(f.file(), reading).motion();
        } catch (BvhFormatException e) {
            return Optional.of(e.getMessage());
        } catch (UncheckedIOException e) {
            return Optional.of(e.getMessage());
        } catch (RuntimeException e) {
            return Optional.of(f.file() + ": could not be read: " + e);
        }
        sampler.add(f.key(), motion);
        return Optional.empty();
    }

    /**
     * Deletes the files {@code folder/*EXT} (not below) that this run did not write: they belong to an
     * earlier run into the same OUTDIR (another sample, other joints) and would be mistaken for this
     * one's. Called only when OUTDIR held a {@code database.json} before, so only a folder this command
     * wrote is touched. Returns how many were deleted.
     */
    private static int removeStale(Path folder, String ext, Set<Path> written) throws IOException {
        if (!Files.isDirectory(folder)) {
            return 0;
        }
        Set<Path> keep = new HashSet<>();
        for (Path p : written) {
            keep.add(p.toAbsolutePath().normalize());
        }
        int removed = 0;
        try (Stream<Path> list = Files.list(folder)) {
            for (Path p : list.toList()) {
                if (Files.isRegularFile(p) && p.getFileName().toString().endsWith(ext)
                        && !keep.contains(p.toAbsolutePath().normalize())) {
                    Files.delete(p);
                    removed++;
                }
            }
        }
        return removed;
    }

    /** Draws the heat maps and the overview figures; returns the files written. */
    private Set<Path> writePictures(AngleDatabase db) throws IOException {
        String note = String.format(Locale.ROOT, "%s%% of %,d frames, seed %d", percent(db.options().fraction()),
                db.frames(), db.options().seed());
        HeatMapPlotter plotter = HeatMapPlotter.withNote(note);
        Map<String, String> stems = db.fileStems();
        List<JointStatistics> drawn = new ArrayList<>();
        for (JointStatistics j : db.joints().values()) {
            if (j.samples() >= Math.max(1, minSamples)) {
                drawn.add(j);
            }
        }
        // the pictures are independent: draw them on all cores
        try {
            drawn.parallelStream().forEach(j -> {
                try {
                    plotter.writePng(j, output.resolve("heatmaps").resolve(stems.get(j.name()) + ".png"));
                } catch (IOException e) {
                    throw new java.io.UncheckedIOException(e);
                }
            });
        } catch (java.io.UncheckedIOException e) {
            throw e.getCause();
        }
        Set<Path> written = new HashSet<>();
        for (JointStatistics j : drawn) {
            written.add(output.resolve("heatmaps").resolve(stems.get(j.name()) + ".png"));
        }
        List<HeatMapPlotter.Panel> panels = new ArrayList<>();
        for (String part : PaperFigures.PARTS) {
            Optional<JointStatistics> j = PaperFigures.choose(db, part);
            panels.add(new HeatMapPlotter.Panel(part, j));
        }
        plotter.writeFigure(panels, 2, output.resolve(FIGURES.get(0)));
        plotter.writeFigure(panels.subList(0, 2), 2, output.resolve(FIGURES.get(1)));
        plotter.writeFigure(panels.subList(2, 4), 2, output.resolve(FIGURES.get(2)));
        for (String figure : FIGURES) {
            written.add(output.resolve(figure));
        }
        return written;
    }

    private static void printSummary(PrintWriter out, AngleDatabase db) {
        int coarse = db.coarseFactor();
        String coarseLabel = number(db.options().binDegrees() * coarse) + "deg";
        out.printf(Locale.ROOT, "%-28s %-22s %5s %8s %8s %9s %9s %9s%n", "joint", "zeta at", "files", "samples",
                "coverage", "tv_mean", "tv_max", "tv_" + coarseLabel);
        for (JointStatistics j : db.joints().values()) {
            out.printf(Locale.ROOT, "%-28s %-22s %5d %8d %8.4f %9s %9s %9s%n", j.name(), j.angleVertex(), j.files(),
                    j.samples(), j.histogram().coverage(), fmt(j.meanTotalVariation(1)), fmt(j.maxTotalVariation(1)),
                    fmt(j.meanTotalVariation(coarse)));
        }
    }

    private static String fmt(double v) {
        return Double.isNaN(v) ? "-" : String.format(Locale.ROOT, "%.4f", v);
    }

    private static String number(double v) {
        return v == Math.rint(v) ? Long.toString((long) v) : Double.toString(v);
    }

    private static String percent(double fraction) {
        return new java.math.BigDecimal(Double.toString(100 * fraction)).stripTrailingZeros().toPlainString();
    }
}
