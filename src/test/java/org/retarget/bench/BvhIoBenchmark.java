package org.retarget.bench;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.StringWriter;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.List;
import java.util.stream.Stream;
import org.retarget.bvh.BvhFile;
import org.retarget.bvh.BvhReader;
import org.retarget.bvh.BvhWriter;

/**
 * Reading and writing the largest shared CMU file against merely reading its lines, side by side.
 *
 * <p>{@code scripts/bench BvhIo [--warmup N] [--rounds N] [FILE.bvh]}; without a file, the largest
 * {@code .bvh} under {@code ../shared/data/bvh/cmu}. Tasks: {@code bytes}
 * ({@link Files#readAllBytes}, the I/O floor), {@code lines} (a {@link BufferedReader#readLine}
 * loop over the file, the baseline of the ratios), {@code read} ({@link BvhReader#read}),
 * {@code write} ({@link BvhWriter#write} of the read motion with the file's own precision to a
 * {@link Writer} that discards, i.e. formatting only), {@code write-file} (writing the same to a
 * real temporary file through a buffered UTF-8 writer), {@code write-stream} (the same through
 * {@link BvhWriter#write(org.retarget.skeleton.Motion, java.io.OutputStream)}, no character
 * encoding) and {@code write-lines} (writing the input's
 * lines, held in memory, to that file the same way: the I/O floor of writing).
 */
public final class BvhIoBenchmark {

    private BvhIoBenchmark() {
    }

    public static void main(String[] args) throws IOException {
        Bench bench = Bench.fromArgs(args);
        Path file = bench.rest().isEmpty() ? largest(Path.of("../shared/data/bvh/cmu"))
                : Path.of(bench.rest().get(0));
        long bytes = Files.size(file);
        BvhFile parsed = BvhReader.read(file);
        BvhWriter writer = BvhWriter.withDecimals(parsed.valueDecimals());
        StringWriter probe = new StringWriter();
        writer.write(parsed.motion(), probe);
        long writtenBytes = probe.toString().getBytes(StandardCharsets.UTF_8).length;
        Path tmp = Files.createTempFile("bvhio", ".bvh");
        try {
            System.out.printf("%s: %d bytes, %d frames x %d channels, %d decimals; written %d bytes%n",
                    file, bytes, parsed.motion().frameCount(), parsed.motion().skeleton().channelCount(),
                    parsed.valueDecimals(), writtenBytes);
            List<String> lines = Files.readAllLines(file, StandardCharsets.UTF_8);
            List<Bench.Result> results = bench.run(List.of(
                    Bench.task("bytes", bytes, () -> readBytes(file)),
                    Bench.task("lines", bytes, () -> countLines(file)),
                    Bench.task("read", bytes, () -> BvhReader.read(file).motion().frameCount()),
                    Bench.task("write", writtenBytes, () -> writeDiscarding(writer, parsed)),
                    Bench.task("write-file", writtenBytes, () -> writeFile(writer, parsed, tmp)),
                    Bench.task("write-stream", writtenBytes, () -> writeStream(writer, parsed, tmp)),
                    Bench.task("write-lines", bytes, () -> writeLines(lines, tmp))));
            bench.print(results, "lines");
        } finally {
            Files.deleteIfExists(tmp);
        }
    }

    static Path largest(Path folder) throws IOException {
        try (Stream<Path> s = Files.walk(folder)) {
            return s.filter(p -> p.toString().endsWith(".bvh")).max(Comparator.comparingLong(p -> {
                try {
                    return Files.size(p);
                } catch (IOException e) {
                    throw new UncheckedIOException(e);
                }
            })).orElseThrow(() -> new IllegalArgumentException("no .bvh file under " + folder));
        }
    }

    private static long readBytes(Path file) {
        try {
            return Files.readAllBytes(file).length;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    private static long writeStream(BvhWriter writer, BvhFile parsed, Path tmp) {
        try (java.io.OutputStream out = new java.io.BufferedOutputStream(Files.newOutputStream(tmp), 1 << 16)) {
            writer.write(parsed.motion(), out);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return tmp.hashCode();
    }

    private static long writeLines(List<String> lines, Path tmp) {
        try (Writer out = Files.newBufferedWriter(tmp, StandardCharsets.UTF_8)) {
            for (String line : lines) {
                out.write(line);
                out.write('\n');
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return lines.size();
    }

    private static long countLines(Path file) {
        long n = 0;
        try (BufferedReader r = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            for (String line = r.readLine(); line != null; line = r.readLine()) {
                n += line.length();
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return n;
    }

    private static long writeDiscarding(BvhWriter writer, BvhFile parsed) {
        CountingWriter out = new CountingWriter();
        try {
            writer.write(parsed.motion(), out);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return out.count;
    }

    private static long writeFile(BvhWriter writer, BvhFile parsed, Path tmp) {
        try (Writer out = Files.newBufferedWriter(tmp, StandardCharsets.UTF_8)) {
            writer.write(parsed.motion(), out);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return tmp.hashCode();
    }

    /** Counts characters and drops them. */
    private static final class CountingWriter extends Writer {
        long count;

        @Override
        public void write(char[] buf, int off, int len) {
            count += len;
        }

        @Override
        public Writer append(CharSequence csq) {
            count += csq.length();
            return this;
        }

        @Override
        public void write(String str, int off, int len) {
            count += len;
        }

        @Override
        public void flush() {
        }

        @Override
        public void close() {
        }
    }
}
