package org.retarget.files;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFileAttributeView;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class AtomicFileTest {

    @TempDir
    Path dir;

    @Test
    void writesTheWholeContentAndCreatesParentFolders() throws IOException {
        Path target = dir.resolve("a/b/out.txt");
        AtomicFile.writeText(target, w -> w.write("hello\n"));
        assertEquals("hello\n", Files.readString(target));
    }

    @Test
    void aFailedWriteLeavesTheOldFileAndNoTemporaryFile() throws IOException {
        Path target = dir.resolve("out.txt");
        Files.writeString(target, "old");
        assertThrows(IOException.class, () -> AtomicFile.writeText(target, w -> {
            w.write("partial");
            throw new IOException("disk full");
        }));
        assertEquals("old", Files.readString(target));
        try (Stream<Path> files = Files.list(dir)) {
            assertEquals(1, files.count());
        }
    }

    @Test
    void aWriteFailureNamesTheTarget() {
        Path target = dir.resolve("out.txt");
        FileSystemException e = assertThrows(FileSystemException.class, () -> AtomicFile.writeText(target, w -> {
            throw new IOException("No space left on device");
        }));
        assertEquals(target + ": No space left on device", e.getMessage());
    }

    @Test
    void aJvmExitingMidWriteLeavesNoTemporaryFile() throws Exception {
        Path target = dir.resolve("out.txt");
        Path javaBin = Path.of(System.getProperty("java.home"), "bin", "java");
        Process p = new ProcessBuilder(javaBin.toString(), "-cp", System.getProperty("java.class.path"),
                AtomicFileExitProbe.class.getName(), target.toString()).redirectErrorStream(true).start();
        String output = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertEquals(3, p.waitFor(), output);
        try (Stream<Path> files = Files.list(dir)) {
            assertEquals(List.of(), files.toList());
        }
    }

    @Test
    void aFolderAsTargetIsRefusedNamingItWithoutATemporaryFile() throws IOException {
        Path folder = Files.createDirectory(dir.resolve("out"));
        FileSystemException e = assertThrows(FileSystemException.class,
                () -> AtomicFile.writeText(folder, w -> w.write("x")));
        assertEquals(folder + ": is a folder, expected a file name", e.getMessage());
        try (Stream<Path> files = Files.list(dir)) {
            assertEquals(List.of(folder), files.toList());
        }
    }

    @Test
    void aNewFileIsReadableByOthersAndAReplacedOneKeepsItsPermissions() throws IOException {
        assumeTrue(Files.getFileStore(dir).supportsFileAttributeView(PosixFileAttributeView.class),
                "POSIX permissions not supported here");
        Path fresh = dir.resolve("new.txt");
        AtomicFile.writeText(fresh, w -> w.write("x"));
        assertEquals("rw-r--r--", PosixFilePermissions.toString(Files.getPosixFilePermissions(fresh)));

        Path existing = dir.resolve("existing.txt");
        Files.writeString(existing, "old");
        Files.setPosixFilePermissions(existing, PosixFilePermissions.fromString("rw-rw-r--"));
        AtomicFile.writeText(existing, w -> w.write("new"));
        assertEquals("rw-rw-r--", PosixFilePermissions.toString(Files.getPosixFilePermissions(existing)));
    }

    @Test
    void aSymbolicLinkIsWrittenThroughAndStaysALink() throws IOException {
        Path real = Files.writeString(Files.createDirectory(dir.resolve("real")).resolve("file.txt"), "old");
        Path link = Files.createSymbolicLink(dir.resolve("link.txt"), Path.of("real/file.txt"));
        AtomicFile.writeText(link, w -> w.write("new"));
        assertTrue(Files.isSymbolicLink(link));
        assertEquals(Path.of("real/file.txt"), Files.readSymbolicLink(link));
        assertEquals("new", Files.readString(real));
        // a link to a file not there yet creates that file, the link stays
        Path dangling = Files.createSymbolicLink(dir.resolve("later.txt"), Path.of("real/later.txt"));
        AtomicFile.writeText(dangling, w -> w.write("made"));
        assertTrue(Files.isSymbolicLink(dangling));
        assertEquals("made", Files.readString(dir.resolve("real/later.txt")));
        try (Stream<Path> files = Files.list(dir.resolve("real"))) {
            assertEquals(2, files.count()); // no temporary left next to the real file
        }
    }

    @Test
    void aFifoIsWrittenDirectlyAndStaysAFifo() throws Exception {
        Path fifo = dir.resolve("pipe");
        Process mk = new ProcessBuilder("mkfifo", fifo.toString()).start();
        assumeTrue(mk.waitFor() == 0, "mkfifo is not available");
        CompletableFuture<String> read = CompletableFuture.supplyAsync(() -> {
            try {
                return Files.readString(fifo);
            } catch (IOException e) {
                throw new java.io.UncheckedIOException(e);
            }
        });
        AtomicFile.writeText(fifo, w -> w.write("through the pipe"));
        assertEquals("through the pipe", read.get(10, TimeUnit.SECONDS));
        assertTrue(Files.readAttributes(fifo, java.nio.file.attribute.BasicFileAttributes.class).isOther(), "the FIFO was replaced by a file");
        try (Stream<Path> files = Files.list(dir)) {
            assertEquals(List.of(fifo), files.toList());
        }
    }

    @Test
    void aKilledRunsTemporaryIsDeletedByTheNextWriteOfThatFile() throws Exception {
        Path target = dir.resolve("out.bvh");
        Path stale = Files.writeString(dir.resolve(".out.bvh1234567890.tmp"), "partial");
        Path otherFiles = Files.writeString(dir.resolve(".other.bvh1234.tmp"), "someone else's");
        Path notOurs = Files.writeString(dir.resolve(".out.bvh-notes.tmp"), "not a temporary name");
        AtomicFile.writeText(target, w -> w.write("done"));
        assertFalse(Files.exists(stale));
        assertTrue(Files.exists(otherFiles));
        assertTrue(Files.exists(notOurs));
        assertEquals("done", Files.readString(target));
    }

    @Test
    void aTemporaryInUseByAnotherProcessIsKept() throws Exception {
        // another JVM holds a temporary of out.bvh locked, as a writer does while it writes
        Path target = dir.resolve("out.bvh");
        Path busy = Files.writeString(dir.resolve(".out.bvh42.tmp"), "being written");
        Path javaBin = Path.of(System.getProperty("java.home"), "bin", "java");
        Process holder = new ProcessBuilder(javaBin.toString(), "-cp", System.getProperty("java.class.path"),
                AtomicFileLockProbe.class.getName(), busy.toString()).start();
        try {
            assertEquals("locked", new java.io.BufferedReader(new java.io.InputStreamReader(holder.getInputStream(),
                    StandardCharsets.UTF_8)).readLine());
            AtomicFile.writeText(target, w -> w.write("done"));
            assertTrue(Files.exists(busy), "a live writer's temporary was deleted");
        } finally {
            holder.destroy();
            holder.waitFor();
        }
    }
}
