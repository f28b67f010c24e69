package org.retarget.pipeline;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.List;
import java.util.OptionalDouble;
import org.retarget.analysis.ContactOptions;
import org.retarget.skeleton.Morphology;
import org.retarget.skeleton.Motion;

/**
 * The distance-based method as one command runs it: {@link DistanceRetargeting#run} with progress
 * shown for long runs, then the summary and the contacts table printed (unless quiet) and the JSON
 * run report written (when asked for). Safe to call from several threads at once when quiet and
 * without a report (a batch).
 */
public final class DgpRetargeter implements Retargeter {
    /** Runs with at least this many frame solves (frames × stages) show progress. */
    public static final int PROGRESS_MIN_SOLVES = 2000;
    /** Contacts listed in the printed summary. */
    static final int CONTACT_ROWS = 8;

    private final DistanceRetargeting dgp;
    private final ContactOptions contactOptions;
    private final Progress progress;
    private final PrintWriter summary;
    private final Path report;

    /**
     * @param summary where the summary and the contacts table go; null: quiet
     * @param report the JSON run report's file; null: none
     */
    public DgpRetargeter(DistanceRetargeting dgp, ContactOptions contactOptions, Progress progress, PrintWriter summary,
            Path report) {
        this.dgp = dgp;
        this.contactOptions = contactOptions;
        this.progress = progress;
        this.summary = summary;
        this.report = report;
    }

    @Override
    public Retargeted retarget(Motion source, Morphology morphology) {
        DgpRun run = run(source, morphology);
        return new Retargeted(run.output(), OptionalDouble.of(run.summary().residual()),
                OptionalDouble.of(run.summary().transferResidual()));
    }

    /** The run, its summary printed and its report written. */
    public DgpRun run(Motion source, Morphology morphology) {
        int solves = source.frameCount() * dgp.settings().steps();
        DgpRun run;
        if (solves >= PROGRESS_MIN_SOLVES) {
            try (Progress.Tracker bar = progress.start("dgp", solves)) {
                run = dgp.run(source, morphology, done -> {
                    if ((done & 63) == 0 || done == solves) {
                        bar.stepTo(done);
                    }
                });
            }
        } else {
            run = dgp.run(source, morphology, done -> { });
        }
        double height = source.skeleton().height();
        List<ContactKept> contacts = summary != null || report != null
                ? RunReport.contacts(source, run, contactOptions) : List.of();
        if (summary != null) {
            RunReport.printSummary(summary, run, contacts, RunReport.episodes(source, run, contactOptions), height,
                    CONTACT_ROWS, contactOptions);
        }
        if (report != null) {
            try {
                RunReport.writeJson(report, run, contacts, height);
            } catch (IOException e) {
                throw new UncheckedIOException(report + ": " + e.getMessage(), e);
            }
        }
        return run;
    }
}
