package org.retarget.pipeline;

import com.fasterxml.jackson.core.JsonEncoding;
import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.retarget.analysis.ContactOptions;
import org.retarget.analysis.ContactSpan;
import org.retarget.analysis.Contacts;
import org.retarget.analysis.PairDistance;
import org.retarget.files.AtomicFile;
import org.retarget.files.Json;
import org.retarget.skeleton.Correspondence;
import org.retarget.skeleton.Motion;
import org.retarget.skeleton.Skeleton;
import org.retarget.solve.StopReason;

/**
 * The run report of {@code --method dgp}: a short summary on stderr and, with {@code --report},
 * a JSON file {@code {"summary": {...}, "contacts": [...], "frames": [...]}} written with Jackson
 * (frames streamed, so a long clip does not build a tree in memory). {@code summary} holds the
 * fields of {@link RunSummary} (among them {@code frames}, {@code iterations}, {@code evaluations},
 * {@code solveSeconds}) plus {@code microsecondsPerEvaluation}, {@code height}, {@code contacts}
 * and the mean contact errors; each frame has {@code frame} (from 0), {@code stress} (the solver's
 * value at the frame's last stage, before the {@link DeviationSmoothing smoothing}),
 * {@code residual} and {@code transferResidual} (of the written output, after it),
 * {@code iterations}, {@code evaluations} and {@code stopReason} ({@code REPEATED_FRAME} where the
 * source repeated its previous frame and so does the output, unsolved).
 */
public final class RunReport {

    private RunReport() {
    }

    /**
     * The source's contacts ({@link Contacts#detect}) and the pair's distance over each span in
     * the source, the transfer and the dgp result.
     */
    public static List<ContactKept> contacts(Motion source, DgpRun run, ContactOptions options) {
        return measured(Contacts.detect(source, options), source, run);
    }

    /**
     * The source's contact episodes ({@link Contacts#episodes}: one row per two body parts touching
     * over overlapping frames, by its closest pair) measured like {@link #contacts}.
     */
    public static List<ContactKept> episodes(Motion source, DgpRun run, ContactOptions options) {
        return measured(Contacts.episodes(Contacts.detect(source, options), source.skeleton()), source, run);
    }

    /**
     * Each span measured in the source, the transfer and the output. Across rigs a vertex stands for
     * its corresponding target vertex (the nearest mapped ancestor where it has none), and target
     * distances are given in source units (divided by {@link Correspondence#sizeRatio()}).
     */
    private static List<ContactKept> measured(List<ContactSpan> spans, Motion source, DgpRun run) {
        List<ContactKept> rows = new ArrayList<>(spans.size());
        Correspondence map = run.map();
        boolean identity = map.isIdentity();
        double scale = 1 / map.sizeRatio();
        List<ContactSpan> onTarget = new ArrayList<>(spans.size());
        for (ContactSpan span : spans) {
            onTarget.add(identity ? span : onTarget(span, map));
        }
        List<PairDistance> inSource = Contacts.measure(spans, source);
        List<PairDistance> inTransfer = Contacts.measure(onTarget, run.transfer());
        List<PairDistance> inOutput = Contacts.measure(onTarget, run.output());
        for (int i = 0; i < spans.size(); i++) {
            ContactSpan span = spans.get(i);
            PairDistance s = inSource.get(i);
            PairDistance t = scaled(inTransfer.get(i), scale);
            PairDistance d = scaled(inOutput.get(i), scale);
            rows.add(new ContactKept(span.nameA(), span.nameB(), span.firstFrame(), span.lastFrame(), s.mean(),
                    t.mean(), d.mean(), s.min(), t.min(), d.min()));
        }
        return rows;
    }

    private static ContactSpan onTarget(ContactSpan span, Correspondence map) {
        int a = targetStandIn(span.vertexA(), map);
        int b = targetStandIn(span.vertexB(), map);
        Skeleton t = map.target();
        return new ContactSpan(a, b, t.name(a), t.name(b), span.firstFrame(), span.lastFrame(), span.minDistance(),
                span.minFrame());
    }

    private static int targetStandIn(int v, Correspondence map) {
        for (int u = v; u >= 0; u = map.source().parent(u)) {
            int w = map.targetOf(u);
            if (w >= 0) {
                return w;
            }
        }
        return 0;
    }

    private static PairDistance scaled(PairDistance d, double scale) {
        return scale == 1.0 ? d : new PairDistance(d.min() * scale, d.mean() * scale, d.max() * scale, d.minFrame());
    }

    /** Mean of |dgp − source| (or |transfer − source| when {@code transfer}) over the contacts; 0 if none. */
    public static double meanContactError(List<ContactKept> contacts, boolean transfer) {
        double sum = 0;
        for (ContactKept c : contacts) {
            sum += transfer ? c.transferError() : c.dgpError();
        }
        return contacts.isEmpty() ? 0 : sum / contacts.size();
    }

    /**
     * The stderr summary: the run's figures, the mean contact error over all contact pairs
     * ({@code contacts}), and with {@code contactRows} > 0 a table of the first {@code tableRows}
     * (e.g. the {@link #episodes}); with no contacts, the test that found none ({@code contactOptions}).
     */
    public static void printSummary(PrintWriter err, DgpRun run, List<ContactKept> contacts,
            List<ContactKept> tableRows, double height, int contactRows, ContactOptions contactOptions) {
        RunSummary s = run.summary();
        err.printf(Locale.ROOT, "dgp: %d frames, %d stage%s, %d pairs + %d inter-frame terms (weight %.3g) per frame,"
                + " delta %.4g%n", s.frames(), s.stages(), s.stages() == 1 ? "" : "s", s.pairs(), s.anchors(),
                s.anchorWeight(), s.delta());
        err.printf(Locale.ROOT, "dgp: iterations/frame mean %.1f max %d; evaluations/frame mean %.1f max %d%n",
                s.meanIterations(), s.maxIterations(), s.meanEvaluations(), s.maxEvaluations());
        err.printf(Locale.ROOT, "dgp: relative residual %.5f (angle transfer %.5f); largest bone-length error %.2e%n",
                s.residual(), s.transferResidual(), s.maxBoneLengthError());
        err.printf(Locale.ROOT, "dgp: mean acceleration %.3fx the source's %.2g units/frame^2 (transfer %.3fx);"
                + " %.2f s, %.0f frames/s%n", s.accelerationRatio(), s.sourceAcceleration(),
                s.transferAccelerationRatio(), s.solveSeconds(), s.framesPerSecond());
        if (!contacts.isEmpty()) {
            double dgp = meanContactError(contacts, false);
            double tr = meanContactError(contacts, true);
            err.printf(Locale.ROOT, "dgp: %d source contact pairs; mean |distance - source| dgp %.3f (%.2f%% of height),"
                    + " transfer %.3f (%.2f%%)%n", contacts.size(), dgp, 100 * dgp / height, tr, 100 * tr / height);
            int shown = Math.min(contactRows, tableRows.size());
            if (shown > 0) {
                err.printf(Locale.ROOT, "  %-34s %13s %9s %9s %9s%n", "contact (closest pair)", "frames", "source",
                        "transfer", "dgp");
                for (int i = 0; i < shown; i++) {
                    ContactKept c = tableRows.get(i);
                    err.printf(Locale.ROOT, "  %-34s %6d-%-6d %9.3f %9.3f %9.3f%n",
                            shorten(c.vertexA() + "-" + c.vertexB(), 34), c.firstFrame(), c.lastFrame(),
                            c.sourceDistance(), c.transferDistance(), c.dgpDistance());
                }
                if (shown < tableRows.size()) {
                    err.printf(Locale.ROOT, "  ... %d more (all in the run report)%n", tableRows.size() - shown);
                }
            }
        } else {
            err.printf(Locale.ROOT, "dgp: no contacts in the source (no vertices %d or more bones apart closer than %.3g%%"
                    + " of its height)%n", contactOptions.minBonesApart(), 100 * contactOptions.thresholdFraction());
        }
        err.flush();
    }

    private static String shorten(String s, int width) {
        return s.length() <= width ? s : s.substring(0, width - 1) + "~";
    }

    /** Writes the JSON report atomically. */
    public static void writeJson(Path file, DgpRun run, List<ContactKept> contacts, double height) throws IOException {
        ObjectMapper mapper = Json.mapper();
        AtomicFile.writeBytes(file, out -> {
            try (JsonGenerator g = mapper.getFactory().createGenerator(out, JsonEncoding.UTF8)) {
                g.useDefaultPrettyPrinter();
                g.writeStartObject();
                ObjectNode summary = mapper.valueToTree(run.summary());
                summary.put("microsecondsPerEvaluation", run.summary().microsecondsPerEvaluation());
                summary.put("height", height);
                summary.put("contacts", contacts.size());
                summary.put("contactErrorDgp", meanContactError(contacts, false));
                summary.put("contactErrorTransfer", meanContactError(contacts, true));
                g.writeFieldName("summary");
                mapper.writeTree(g, summary);
                g.writeFieldName("contacts");
                mapper.writeValue(g, contacts);
                g.writeArrayFieldStart("frames");
                FrameLog log = run.frames();
                for (int t = 0; t < log.frameCount(); t++) {
                    g.writeStartObject();
                    g.writeNumberField("frame", t);
                    g.writeNumberField("stress", log.stress(t));
                    g.writeNumberField("residual", log.residual(t));
                    g.writeNumberField("transferResidual", log.transferResidual(t));
                    g.writeNumberField("iterations", log.iterations(t));
                    g.writeNumberField("evaluations", log.evaluations(t));
                    g.writeStringField("stopReason", log.stopReason(t).map(StopReason::name).orElse("REPEATED_FRAME"));
                    g.writeEndObject();
                }
                g.writeEndArray();
                g.writeEndObject();
            }
        });
    }
}
