package org.retarget.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.retarget.analysis.AngleDatabase;
import org.retarget.analysis.JointGrouping;
import org.retarget.analysis.Naturalness;
import org.retarget.bvh.BvhFile;
import org.retarget.files.AtomicFile;
import org.retarget.files.CsvFields;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code retarget check OUT.bvh --against OUTDIR}: how natural a motion's postures are by a database's standards. */
@Command(name = "check", header = "Scores a motion's naturalness against a database from 'retarget stats'.", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        sortOptions = false, usageHelpWidth = 100,
        description = {"Per joint, the share of the motion's frames whose (zeta, omega) fall in bins that a "
            + "database made by 'retarget stats' never visits (never) or visits rarely (rare): a naturalness "
            + "figure to compare, e.g., a dgp result with a transfer result. Joints match by name.", ""},
        footerHeading = "%nExample:%n",
        footer = {"  retarget stats ../shared/data/bvh/cmu -o db --sample 0.1",
            "  retarget check walk_dgp.bvh --against db",
            "  retarget check walk_transfer.bvh --against db --coarsen 5 --csv walk_transfer_check.csv"})
public final class CheckCommand implements Callable<Integer> {

    @Parameters(index = "0", paramLabel = "IN.bvh", description = "The motion to check.")
    Path input;

    @Option(names = "--against", paramLabel = "OUTDIR", required = true,
            description = "A folder written by 'retarget stats'. e.g. --against out/db-cmu")
    Path against;

    @Option(names = "--rare-mass", paramLabel = "Q", defaultValue = "0.01",
            description = "A visited bin is rare when it is among the least-visited bins that together hold at most "
                + "Q of the joint's database samples (default: ${DEFAULT-VALUE}; 0: only never-visited bins count). e.g. --rare-mass 0.05")
    double rareMass;

    @Option(names = "--coarsen", paramLabel = "K", defaultValue = "1",
            description = "Compare on bins K times the database's (K must divide 180/bin; default: ${DEFAULT-VALUE}). e.g. --coarsen 5")
    int coarsen;

    @Option(names = "--csv", paramLabel = "FILE", description = "Also write the table as CSV. e.g. --csv out/walk_check.csv")
    Path csv;

    @Mixin
    PositionChannelsOption positionChannels;

    @Mixin
    VerboseOption verbose;

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        if (!(rareMass >= 0 && rareMass < 1)) {
            throw new UserError(ExitCode.USAGE, "--rare-mass must be in [0, 1), was " + rareMass);
        }
        AngleDatabase db;
        try {
            db = AngleDatabase.read(against);
        } catch (IOException e) {
            throw new UserError(ExitCode.IO_ERROR, e.getMessage(), e);
        }
        int rows = org.retarget.analysis.AngleHistogram.rowsFor(db.options().binDegrees());
        if (coarsen < 1 || rows % coarsen != 0) {
            throw new UserError(ExitCode.USAGE, "--coarsen must divide " + rows + " (180° / the database's "
                    + number(db.options().binDegrees()) + "° bins), was " + coarsen);
        }
        if (csv != null) {
            Outputs.checkOutput("--csv", csv, List.of(input, against.resolve("database.json")));
        }
        BvhFile file = Inputs.read(input, positionChannels.reading, spec.commandLine().getErr());
        Naturalness.Report report = Naturalness.check(file.motion(), db, rareMass, coarsen);
        PrintWriter out = spec.commandLine().getOut();
        out.printf(Locale.ROOT, "%s against %s (%s, bins of %s°, %,d sampled frames from %d file%s; rare: lowest %s of the mass)%n",
                input, against, db.options().rule(), number(db.options().binDegrees() * coarsen), db.sampledFrames(0), db.files(),
                db.files() == 1 ? "" : "s",
                number(rareMass));
        out.printf(Locale.ROOT, "%-28s %7s %8s %8s %10s%n", "joint", "frames", "never", "rare", "unnatural");
        int unknown = 0;
        for (Naturalness.Joint j : report.joints()) {
            if (!j.inDatabase()) {
                unknown++;
                out.printf(Locale.ROOT, "%-28s %7s %8s %8s %10s%n", j.joint(), "-", "-", "-", "not in database");
                continue;
            }
            out.printf(Locale.ROOT, "%-28s %7d %7.2f%% %7.2f%% %9.2f%%%n", j.joint(), j.frames(), 100 * j.neverShare(),
                    100 * j.rareShare(), 100 * j.unnaturalShare());
        }
        if (unknown == report.joints().size()) {
            out.printf(Locale.ROOT, "none of the %d joints is in the database (joints match by %s); use a database of"
                    + " the same naming convention, or one made with 'retarget stats --group normalised'%n",
                    unknown, db.options().grouping() == JointGrouping.NAME ? "exact name"
                            : "normalised name");
        } else {
            printMeans(out, report, unknown);
        }
        out.flush();
        writeCsv(report);
        return ExitCode.OK.code();
    }

    private static void printMeans(PrintWriter out, Naturalness.Report report, int unknown) {
        out.printf(Locale.ROOT, "mean over %d joints: never %.2f%%, unnatural %.2f%%; frames with a joint in a never-visited"
                + " bin: %,d of %,d (%.2f%%)%s%n", report.joints().size() - unknown, 100 * report.meanNeverShare(),
                100 * report.meanUnnaturalShare(), report.framesAnyNever(), report.frames(),
                report.frames() == 0 ? 0.0 : 100.0 * report.framesAnyNever() / report.frames(),
                unknown > 0 ? "; " + unknown + " joints not in the database" : "");
    }

    private void writeCsv(Naturalness.Report report) throws IOException {
        if (csv != null) {
            AtomicFile.writeText(csv, w -> {
                w.write("joint,frames,never,rare,never_share,rare_share,unnatural_share,rare_threshold\n");
                for (Naturalness.Joint j : report.joints()) {
                    if (j.inDatabase()) {
                        w.write(String.format(Locale.ROOT, "%s,%d,%d,%d,%.6f,%.6f,%.6f,%d%n", CsvFields.quote(j.joint()),
                                j.frames(), j.never(), j.rare(), j.neverShare(), j.rareShare(), j.unnaturalShare(),
                                j.threshold()));
                    } else {
                        w.write(CsvFields.quote(j.joint()) + ",0,,,,,,\n");
                    }
                }
            });
        }
    }

    private static String number(double v) {
        return v == Math.rint(v) ? Long.toString((long) v) : Double.toString(v);
    }
}
