package org.retarget.analysis;

import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.BufferedReader;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import org.retarget.files.AtomicFile;
import org.retarget.files.CsvFields;
import org.retarget.files.Json;
import org.retarget.represent.AncestorRule;

/**
 * The (ζ, ω) statistics of a motion database (Section V of the paper): per joint name, the
 * histograms of the sampled frames. Immutable. Written to and read from a folder:
 * <ul>
 * <li>{@code database.json}: the sampling options (and the joint grouping), counts of files and frames, and per joint its
 * histogram file, sample size, coverage and angle vertex;</li>
 * <li>{@code summary.csv}: per joint the sample size, coverage and stability across repeats;</li>
 * <li>{@code histograms/NAME.csv}: the first repeat's non-empty bins,
 * {@code zeta_from,zeta_to,omega_from,omega_to,count} (degrees).</li>
 * </ul>
 */
public final class AngleDatabase {
    /** Bins are compared for stability also at this many times the bin size. */
    public static final int COARSE_FACTOR = 5;

    private final SamplingOptions options;
    private final int files;
    private final long frames;
    private final long[] sampledFrames;
    private final Map<String, JointStatistics> joints;

    AngleDatabase(SamplingOptions options, int files, long frames, long[] sampledFrames,
            Map<String, JointStatistics> joints) {
        this.options = options;
        this.files = files;
        this.frames = frames;
        this.sampledFrames = sampledFrames.clone();
        this.joints = Collections.unmodifiableMap(new LinkedHashMap<>(joints));
    }

    public SamplingOptions options() {
        return options;
    }

    /** Files that were read. */
    public int files() {
        return files;
    }

    /** All frames of those files. */
    public long frames() {
        return frames;
    }

    /** Frames drawn in repeat {@code r}. */
    public long sampledFrames(int r) {
        return sampledFrames[r];
    }

    /** Joints in name order of first appearance. */
    public Map<String, JointStatistics> joints() {
        return joints;
    }

    /** The joint with this name, if the database has it. */
    public Optional<JointStatistics> joint(String name) {
        return Optional.ofNullable(joints.get(name));
    }

    /** The coarse factor used for stability, or 1 when the bins are too coarse to merge. */
    public int coarseFactor() {
        int rows = AngleHistogram.rowsFor(options.binDegrees());
        return rows % COARSE_FACTOR == 0 ? COARSE_FACTOR : 1;
    }

    /** File names (without folder) for each joint's histogram and picture: safe characters, unique. */
    public Map<String, String> fileStems() {
        Map<String, String> stems = new LinkedHashMap<>();
        Set<String> used = new HashSet<>();
        for (String name : joints.keySet()) {
            String base = name.replaceAll("[^A-Za-z0-9._-]", "_");
            if (base.isEmpty() || base.startsWith(".")) {
                base = "_" + base;
            }
            String stem = base;
            for (int k = 2; !used.add(stem.toLowerCase(Locale.ROOT)); k++) {
                stem = base + "~" + k;
            }
            stems.put(name, stem);
        }
        return stems;
    }

    /** Writes database.json, summary.csv and histograms/ into {@code dir}. */
    public void write(Path dir) throws IOException {
        Map<String, String> stems = fileStems();
        Path histDir = dir.resolve("histograms");
        for (JointStatistics j : joints.values()) {
            AngleHistogram h = j.histogram();
            AtomicFile.writeText(histDir.resolve(stems.get(j.name()) + ".csv"), out -> {
                out.write("zeta_from,zeta_to,omega_from,omega_to,count\n");
                for (int k = 0; k < h.nonEmpty(); k++) {
                    int b = h.bin(k);
                    out.write(String.format(Locale.ROOT, "%s,%s,%s,%s,%d%n", num(h.zetaFrom(b)),
                            num(h.zetaFrom(b) + h.binDegrees()), num(h.omegaFrom(b)),
                            num(h.omegaFrom(b) + h.binDegrees()), h.countAt(k)));
                }
            });
        }
        int coarse = coarseFactor();
        AtomicFile.writeText(dir.resolve("summary.csv"), out -> {
            out.write("joint,angle_vertex,files,samples,non_empty_bins,bins,coverage,tv_mean,tv_max,tv_mean_"
                    + num(options.binDegrees() * coarse) + "deg,histogram\n");
            for (JointStatistics j : joints.values()) {
                AngleHistogram h = j.histogram();
                out.write(String.format(Locale.ROOT, "%s,%s,%d,%d,%d,%d,%.6f,%s,%s,%s,%s%n", CsvFields.quote(j.name()),
                        CsvFields.quote(j.angleVertex()), j.files(), j.samples(), h.nonEmpty(), h.binCount(), h.coverage(),
                        fmt(j.meanTotalVariation(1)), fmt(j.maxTotalVariation(1)), fmt(j.meanTotalVariation(coarse)),
                        CsvFields.quote("histograms/" + stems.get(j.name()) + ".csv")));
            }
        });
        ObjectMapper mapper = Json.mapper().enable(SerializationFeature.INDENT_OUTPUT);
        ObjectNode root = mapper.createObjectNode();
        root.put("format", "retarget-angle-database-1");
        root.put("binDegrees", options.binDegrees());
        root.put("ancestors", options.rule().optionName());
        root.put("grouping", options.grouping().optionName());
        root.put("sample", options.fraction());
        root.put("repeats", options.repeats());
        root.put("seed", options.seed());
        root.put("files", files);
        root.put("frames", frames);
        ArrayNode sampled = root.putArray("sampledFrames");
        for (long s : sampledFrames) {
            sampled.add(s);
        }
        ArrayNode list = root.putArray("joints");
        for (JointStatistics j : joints.values()) {
            ObjectNode o = list.addObject();
            o.put("name", j.name());
            o.put("angleVertex", j.angleVertex());
            o.put("files", j.files());
            o.put("samples", j.samples());
            o.put("coverage", j.histogram().coverage());
            o.put("histogram", "histograms/" + stems.get(j.name()) + ".csv");
        }
        AtomicFile.writeBytes(dir.resolve("database.json"), out -> mapper.writeValue(out, root));
    }

    /** Reads a database written by {@link #write}: the first repeat's histograms only. */
    public static AngleDatabase read(Path dir) throws IOException {
        Path json = dir.resolve("database.json");
        if (!Files.isRegularFile(json)) {
            throw new IOException(dir + ": not a statistics folder (no database.json; make one with 'retarget stats')");
        }
        JsonNode root;
        try {
            root = new ObjectMapper().readTree(json.toFile());
        } catch (JsonProcessingException e) {
            JsonLocation at = e.getLocation();
            throw new IOException(json + (at == null ? "" : ":" + at.getLineNr() + ":" + at.getColumnNr())
                    + ": not valid JSON: " + e.getOriginalMessage().lines().findFirst().orElse(""), e);
        }
        if (!"retarget-angle-database-1".equals(root.path("format").asText())) {
            throw new IOException(json + ": unknown format \"" + root.path("format").asText()
                    + "\", expected \"retarget-angle-database-1\" (written by 'retarget stats')");
        }
        double bin = root.path("binDegrees").asDouble();
        SamplingOptions options;
        try {
            options = new SamplingOptions(root.path("sample").asDouble(), 1, root.path("seed").asLong(),
                    bin, AncestorRule.fromOptionName(root.path("ancestors").asText()),
                    JointGrouping.fromOptionName(root.path("grouping").asText("name")));
        } catch (IllegalArgumentException e) {
            throw new IOException(json + ": bad sampling options: " + e.getMessage(), e);
        }
        Map<String, JointStatistics> joints = new LinkedHashMap<>();
        for (JsonNode j : root.path("joints")) {
            Path file = dir.resolve(j.path("histogram").asText());
            joints.put(j.path("name").asText(), new JointStatistics(j.path("name").asText(),
                    j.path("angleVertex").asText(), j.path("files").asInt(), List.of(readHistogram(file, bin))));
        }
        long[] sampled = {root.path("sampledFrames").path(0).asLong()};
        return new AngleDatabase(options, root.path("files").asInt(), root.path("frames").asLong(), sampled, joints);
    }

    private static AngleHistogram readHistogram(Path file, double bin) throws IOException {
        int rows = AngleHistogram.rowsFor(bin);
        List<int[]> entries = new ArrayList<>();
        try (BufferedReader r = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            String line = r.readLine();
            int lineNumber = 1;
            while ((line = r.readLine()) != null) {
                lineNumber++;
                if (line.isBlank()) {
                    continue;
                }
                String[] f = line.split(",");
                try {
                    double z = Double.parseDouble(f[0]);
                    double w = Double.parseDouble(f[2]);
                    int count = Integer.parseInt(f[4].trim());
                    int row = (int) Math.round(z / bin);
                    int col = (int) Math.round(w / bin);
                    entries.add(new int[] {row * 2 * rows + col, count});
                } catch (RuntimeException e) {
                    throw new IOException(file + ":" + lineNumber + ": expected zeta_from,zeta_to,omega_from,omega_to,count,"
                            + " found \"" + line + "\"", e);
                }
            }
        } catch (UncheckedIOException e) {
            throw e.getCause();
        }
        int[] b = new int[entries.size()];
        int[] c = new int[entries.size()];
        for (int i = 0; i < b.length; i++) {
            b[i] = entries.get(i)[0];
            c[i] = entries.get(i)[1];
        }
        try {
            return AngleHistogram.ofCounts(bin, b, c);
        } catch (IllegalArgumentException e) {
            throw new IOException(file + ": " + e.getMessage(), e);
        }
    }

    private static String num(double v) {
        return v == Math.rint(v) ? Long.toString((long) v) : String.format(Locale.ROOT, "%s", v);
    }

    private static String fmt(double v) {
        return Double.isNaN(v) ? "" : String.format(Locale.ROOT, "%.6f", v);
    }
}
