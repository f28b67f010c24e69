package org.retarget.files;

import java.io.BufferedWriter;
import java.io.IOException;
import java.io.OutputStream;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.attribute.PosixFileAttributeView;
import java.nio.file.attribute.PosixFilePermission;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;

/**
 * Writes a file through a temporary sibling that is moved into place only when the content is
 * complete, so a reader never sees a partial file and a failed run leaves the old file intact.
 */
public final class AtomicFile {

    /** Produces the content into a stream. */
    @FunctionalInterface
    public interface StreamContent {
        void writeTo(OutputStream out) throws IOException;
    }

    /** Produces the content as text. */
    @FunctionalInterface
    public interface TextContent {
        void writeTo(Writer out) throws IOException;
    }

    private AtomicFile() {
    }

    /**
     * Temporary files being written. A JVM that exits mid-write (Ctrl-C, SIGTERM, {@code System.exit}
     * from another thread) runs no {@code finally} of the writing threads, so a shutdown hook deletes
     * these instead of leaving {@code .NAME...tmp} files behind. (SIGKILL runs no hook.)
     */
    private static final class Pending {
        static final Set<Path> FILES = ConcurrentHashMap.newKeySet();

        static {
            Runtime.getRuntime().addShutdownHook(new Thread(Pending::deleteAll, "retarget-temporary-files"));
        }

        private static void deleteAll() {
            for (Path p : FILES) {
                try {
                    Files.deleteIfExists(p);
                } catch (IOException e) {
                    // exiting anyway: nothing better to do than leave it
                }
            }
        }
    }

    /** Writes UTF-8 text to {@code target} atomically. */
    public static void writeText(Path target, TextContent content) throws IOException {
        writeBytes(target, out -> {
            Writer w = new BufferedWriter(new java.io.OutputStreamWriter(out, StandardCharsets.UTF_8), 1 << 16);
            content.writeTo(w);
            w.flush();
        });
    }

    /**
     * Writes bytes to {@code target} atomically; parent folders are created. A failure while writing
     * is a {@link FileSystemException} naming {@code target}.
     */
    public static void writeBytes(Path target, StreamContent content) throws IOException {
        Path absolute = target.toAbsolutePath();
        if (Files.isDirectory(absolute)) {
            throw new FileSystemException(target.toString(), null, "is a folder, expected a file name");
        }
        Path dir = absolute.getParent();
        Files.createDirectories(dir);
        Path tmp = Files.createTempFile(dir, "." + absolute.getFileName(), ".tmp");
        Pending.FILES.add(tmp);
        boolean moved = false;
        try {
            givePermissions(tmp, absolute);
            try (OutputStream out = new java.io.BufferedOutputStream(Files.newOutputStream(tmp), 1 << 16)) {
                content.writeTo(out);
            } catch (FileSystemException e) {
                throw e;
            } catch (IOException e) {
                // "No space left on device" and the like name no file: name the one being written
                FileSystemException named = new FileSystemException(target.toString(), null,
                        e.getMessage() == null ? e.toString() : e.getMessage());
                named.initCause(e);
                throw named;
            }
            try {
                Files.move(tmp, absolute, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(tmp, absolute, StandardCopyOption.REPLACE_EXISTING);
            }
            moved = true;
        } finally {
            try {
                if (!moved) {
                    Files.deleteIfExists(tmp);
                }
            } finally {
                Pending.FILES.remove(tmp);
            }
        }
    }

    /**
     * Temporary files are created owner-only (0600); an output should look like any other file the
     * user writes: the permissions of the file it replaces, or {@code rw-r--r--} for a new one.
     */
    private static void givePermissions(Path tmp, Path target) throws IOException {
        if (!Files.getFileStore(tmp).supportsFileAttributeView(PosixFileAttributeView.class)) {
            return;
        }
        Set<PosixFilePermission> permissions = Files.exists(target)
                ? Files.getPosixFilePermissions(target)
                : PosixFilePermissions.fromString("rw-r--r--");
        Files.setPosixFilePermissions(tmp, permissions);
    }

    /** Whether two paths name the same existing file, or the same path when either does not exist. */
    public static boolean sameFile(Path a, Path b) throws IOException {
        if (Files.exists(a) && Files.exists(b)) {
            return Files.isSameFile(a, b);
        }
        return a.toAbsolutePath().normalize().equals(b.toAbsolutePath().normalize());
    }
}
