package org.retarget.pipeline;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.OptionalDouble;
import org.retarget.files.AtomicFile;
import org.retarget.files.Json;

/**
 * What a batch wrote into its output folder, kept across runs in {@code OUTDIR/.retarget-batch.jsonl}:
 * one JSON line per written file (its path relative to the folder, the settings it was made with,
 * frames, seconds and residuals), appended and flushed as each file is done, so a run that is killed
 * keeps the lines of the files it finished. A later {@code --skip-existing} run reads it to tell
 * outputs of the same settings (skipped, their figures carried into the summary) from outputs made
 * otherwise (made again). A line cut short by a kill is ignored; the latest line of a file counts.
 * Opening a log whose lines repeat a file or were cut short rewrites it (atomically) with the latest
 * line of each file, so re-running a batch into the same folder does not grow it without end.
 */
public final class BatchLog implements AutoCloseable {
    /** The log's name inside the output folder. */
    public static final String FILE_NAME = ".retarget-batch.jsonl";

    /** One recorded output. */
    public record Entry(String settings, int frames, double seconds, OptionalDouble residual,
            OptionalDouble transferResidual) {
    }

    private final Path folder;
    private final String settings;
    private final Map<String, Entry> earlier;
    private final ObjectMapper json = Json.mapper();
    private Writer out;

    private BatchLog(Path folder, String settings, Map<String, Entry> earlier) {
        this.folder = folder;
        this.settings = settings;
        this.earlier = earlier;
    }

    /** The log of {@code folder} (read if it exists), for a run with {@code settings}. */
    public static BatchLog open(Path folder, String settings) throws IOException {
        Map<String, Entry> earlier = new HashMap<>();
        Path file = folder.resolve(FILE_NAME);
        if (Files.isRegularFile(file)) {
            ObjectMapper json = Json.mapper();
            List<String> lines = Files.readAllLines(file, StandardCharsets.UTF_8);
            Map<String, String> latestLines = new LinkedHashMap<>();
            for (String line : lines) {
                try {
                    JsonNode n = json.readTree(line);
                    String output = n.get("output").asText();
                    earlier.put(output, new Entry(n.get("settings").asText(),
                            n.get("frames").asInt(), n.get("seconds").asDouble(), number(n.get("residual")),
                            number(n.get("transferResidual"))));
                    latestLines.remove(output);
                    latestLines.put(output, line);
                } catch (IOException | NullPointerException e) {
                    // a line cut short by a killed run: that file has no record
                }
            }
            if (latestLines.size() < lines.size()) {
                AtomicFile.writeText(file, w -> {
                    for (String line : latestLines.values()) {
                        w.write(line);
                        w.write('\n');
                    }
                });
            }
        }
        return new BatchLog(folder, settings, earlier);
    }

    private static OptionalDouble number(JsonNode n) {
        return n == null || n.isNull() ? OptionalDouble.empty() : OptionalDouble.of(n.asDouble());
    }

    /** The settings of this run. */
    public String settings() {
        return settings;
    }

    /** The latest earlier record of {@code output}, or null. */
    public Entry latest(Path output) {
        return earlier.get(key(output));
    }

    private String key(Path output) {
        Path abs = output.toAbsolutePath().normalize();
        Path base = folder.toAbsolutePath().normalize();
        return (abs.startsWith(base) ? base.relativize(abs) : abs).toString().replace('\\', '/');
    }

    /** Appends the record of a written file (and flushes it). */
    public synchronized void record(Path output, BatchRunner.Outcome o, double seconds) {
        Map<String, Object> row = new LinkedHashMap<>();
        row.put("output", key(output));
        row.put("settings", settings);
        row.put("frames", o.frames());
        row.put("seconds", seconds);
        row.put("residual", o.residual().isPresent() ? o.residual().getAsDouble() : null);
        row.put("transferResidual", o.transferResidual().isPresent() ? o.transferResidual().getAsDouble() : null);
        try {
            if (out == null) {
                Files.createDirectories(folder);
                out = Files.newBufferedWriter(folder.resolve(FILE_NAME), StandardCharsets.UTF_8,
                        StandardOpenOption.CREATE, StandardOpenOption.APPEND);
            }
            out.write(json.writeValueAsString(row));
            out.write('\n');
            out.flush();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    @Override
    public synchronized void close() throws IOException {
        if (out != null) {
            out.close();
        }
    }

    /** Settings as one line: {@code options} in the given order, joined by spaces. */
    public static String settingsOf(List<String> options) {
        return String.join(" ", options);
    }
}
