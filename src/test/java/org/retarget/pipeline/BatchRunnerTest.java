package org.retarget.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.OptionalDouble;
import java.util.Set;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class BatchRunnerTest {
    @TempDir
    Path dir;

    private Path library(int n) throws IOException {
        Path lib = dir.resolve("lib");
        for (int i = 0; i < n; i++) {
            Path f = lib.resolve("s" + (i % 3)).resolve("clip" + i + (i % 4 == 0 ? ".BVH" : ".bvh"));
            Files.createDirectories(f.getParent());
            Files.writeString(f, "x");
        }
        Files.writeString(lib.resolve("notes.txt"), "not a clip");
        return lib;
    }

    @Test
    void planMirrorsPathsUnderTheOutputFolder() throws IOException {
        Path lib = library(5);
        Path single = Files.writeString(dir.resolve("one.bvh"), "x");
        List<BatchRunner.Job> jobs = BatchRunner.plan(List.of(lib, single), dir.resolve("out"));
        assertEquals(6, jobs.size());
        for (BatchRunner.Job j : jobs) {
            if (j.input().equals(single)) {
                assertEquals(dir.resolve("out/one.bvh"), j.output());
            } else {
                assertEquals(dir.resolve("out").resolve(lib.relativize(j.input()).toString()), j.output());
            }
        }
    }

    @Test
    void planRefusesCollisionsAndOverwritingInputs() throws IOException {
        Path a = Files.createDirectories(dir.resolve("a"));
        Path b = Files.createDirectories(dir.resolve("b"));
        Files.writeString(a.resolve("x.bvh"), "x");
        Files.writeString(b.resolve("x.bvh"), "x");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> BatchRunner.plan(List.of(a, b), dir.resolve("out")));
        assertEquals(a.resolve("x.bvh") + " and " + b.resolve("x.bvh") + " would both be written to "
                + dir.resolve("out/x.bvh"), e.getMessage());
        IllegalArgumentException same = assertThrows(IllegalArgumentException.class,
                () -> BatchRunner.plan(List.of(a.resolve("x.bvh")), a));
        assertEquals("the output " + a.resolve("x.bvh") + " would replace its input", same.getMessage());
    }

    @Test
    void filesUnderTheOutputFolderAreNotInputs() throws IOException {
        Path lib = library(3);
        Path out = lib.resolve("retargeted");
        Files.createDirectories(out);
        Files.writeString(out.resolve("old.bvh"), "x");
        List<BatchRunner.Job> jobs = BatchRunner.plan(List.of(lib), out);
        assertEquals(3, jobs.size());
    }

    @Test
    void anInputFolderInsideTheOutputFolderIsReadWhole() throws IOException {
        Path lib = library(4);
        List<BatchRunner.Job> jobs = BatchRunner.plan(List.of(lib.resolve("s0")), lib);
        assertEquals(List.of(lib.resolve("clip0.BVH"), lib.resolve("clip3.bvh")),
                jobs.stream().map(BatchRunner.Job::output).toList());
    }

    @Test
    void theOutputFolderBeingTheInputFolderIsRefusedAsReplacingInputs() throws IOException {
        Path lib = library(2);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> BatchRunner.plan(List.of(lib), lib));
        assertEquals("the output " + lib.resolve("s0/clip0.BVH") + " would replace its input", e.getMessage());
    }

    @Test
    void shardsAreDisjointAndCoverEveryJob() throws IOException {
        List<BatchRunner.Job> jobs = BatchRunner.plan(List.of(library(23)), dir.resolve("out"));
        for (int n = 1; n <= 7; n++) {
            Set<Path> seen = new HashSet<>();
            int total = 0;
            for (int i = 1; i <= n; i++) {
                List<BatchRunner.Job> shard = BatchRunner.shard(jobs, i, n);
                assertTrue(Math.abs(shard.size() - 23.0 / n) < 1, "balanced");
                for (BatchRunner.Job j : shard) {
                    assertTrue(seen.add(j.input()), "disjoint: " + j.input());
                }
                total += shard.size();
            }
            assertEquals(23, total);
            assertEquals(23, seen.size());
        }
        assertThrows(IllegalArgumentException.class, () -> BatchRunner.shard(jobs, 0, 3));
        assertThrows(IllegalArgumentException.class, () -> BatchRunner.shard(jobs, 4, 3));
    }

    @Test
    void aFailingFileIsReportedAndTheOthersRun() throws IOException {
        List<BatchRunner.Job> jobs = BatchRunner.plan(List.of(library(6)), dir.resolve("out"));
        AtomicInteger calls = new AtomicInteger();
        List<BatchRunner.FileResult> seen = new ArrayList<>();
        BatchRunner.Summary s = BatchRunner.run(jobs, 2, false, (in, out) -> {
            calls.incrementAndGet();
            if (in.getFileName().toString().equals("clip3.bvh")) {
                throw new IllegalStateException("clip3 is broken");
            }
            Files.createDirectories(out.getParent());
            Files.writeString(out, "done");
            return new BatchRunner.Outcome(7, OptionalDouble.of(0.5), OptionalDouble.empty());
        }, r -> {
            synchronized (seen) {
                seen.add(r);
            }
        });
        assertEquals(6, calls.get());
        assertEquals(6, seen.size());
        assertEquals(5, s.count(BatchRunner.Status.OK));
        assertEquals(1, s.count(BatchRunner.Status.FAILED));
        BatchRunner.FileResult failed = s.files().stream().filter(r -> r.status() == BatchRunner.Status.FAILED)
                .findFirst().orElseThrow();
        assertEquals("clip3.bvh", failed.file().getFileName().toString());
        assertEquals("clip3 is broken", failed.message());
        for (int k = 1; k < s.files().size(); k++) {
            assertTrue(s.files().get(k - 1).file().toString().compareTo(s.files().get(k).file().toString()) < 0);
        }
        BatchRunner.writeSummary(s, dir.resolve("out"), "summary");
        List<String> csv = Files.readAllLines(dir.resolve("out/summary.csv"));
        assertEquals(7, csv.size());
        assertEquals("file,output,status,frames,seconds,residual,transfer_residual,message", csv.get(0));
        assertTrue(csv.stream().anyMatch(l -> l.contains(",failed,,") && l.endsWith(",,,clip3 is broken")), csv.toString());
        assertEquals(5, csv.stream().filter(l -> l.contains(",ok,7,")).count(), csv.toString());
        String json = Files.readString(dir.resolve("out/summary.json"));
        assertTrue(json.contains("\"failed\" : 1"), json);
        assertTrue(json.contains("\"message\" : \"clip3 is broken\""), json);
        assertTrue(json.contains("\"status\" : \"failed\",\n    \"frames\" : null,"), json);
        assertTrue(BatchRunner.table(s).contains("6 files: 5 written, 0 skipped, 1 failed"), BatchRunner.table(s));
    }

    @Test
    void skipExistingLeavesFinishedOutputsAlone() throws IOException {
        List<BatchRunner.Job> jobs = BatchRunner.plan(List.of(library(4)), dir.resolve("out"));
        Path done = jobs.get(1).output();
        Files.createDirectories(done.getParent());
        Files.writeString(done, "earlier run");
        AtomicInteger calls = new AtomicInteger();
        BatchRunner.Summary s = BatchRunner.run(jobs, 1, true, (in, out) -> {
            calls.incrementAndGet();
            Files.createDirectories(out.getParent());
            Files.writeString(out, "new");
            return new BatchRunner.Outcome(1, OptionalDouble.empty(), OptionalDouble.empty());
        }, r -> { });
        assertEquals(3, calls.get());
        assertEquals(1, s.count(BatchRunner.Status.SKIPPED));
        assertEquals(BatchRunner.Status.SKIPPED, s.files().get(1).status());
        assertEquals("earlier run", Files.readString(done));
        BatchRunner.Summary one = new BatchRunner.Summary(s.files().subList(1, 2), 0.25, 1);
        assertTrue(BatchRunner.table(one).endsWith("1 file: 0 written, 1 skipped, 0 failed; 0.25 s on 1 thread\n"),
                BatchRunner.table(one));
    }
}
