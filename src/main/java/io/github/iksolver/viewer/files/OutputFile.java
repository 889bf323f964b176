package io.github.iksolver.viewer.files;

import java.io.IOException;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.NotDirectoryException;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;

/**
 * Writes an image the command line names without harming what is there: only a regular file (or
 * a link to one) is replaced, or a new path created; never a folder, a named pipe or a device.
 * The image is written to a temporary file beside the target and moved into place, so a failed
 * write leaves the old file as it was. The file gets the permissions a new file gets (the umask's),
 * whatever the format, or keeps those of the file it replaces.
 */
public final class OutputFile {
    /** Writes the whole content into a fresh file. */
    public interface Content {
        void writeTo(Path file) throws IOException;
    }

    private OutputFile() {
    }

    /** Writes {@code image} as a PNG file (see {@link #write}); returns the absolute path written. */
    public static Path png(java.awt.image.BufferedImage image, Path target) throws IOException {
        return write(target, written -> {
            if (!javax.imageio.ImageIO.write(image, "png", written.toFile())) {
                throw new IOException("no PNG writer is available");
            }
        });
    }

    /**
     * @return the absolute path written
     * @throws IOException naming the reason: a folder, not a regular file, a parent that is not a
     *     folder, or the write itself failing
     */
    public static Path write(Path target, Content content) throws IOException {
        Path file = target.toAbsolutePath();
        if (Files.isSymbolicLink(file) && Files.isRegularFile(file)) {
            file = file.toRealPath();
        }
        if (Files.isDirectory(file)) {
            throw new FileAlreadyExistsException(file.toString(), null, "is a folder, not a file");
        }
        if (Files.exists(file, LinkOption.NOFOLLOW_LINKS) && !Files.isRegularFile(file, LinkOption.NOFOLLOW_LINKS)) {
            throw new FileAlreadyExistsException(file.toString(), null, "is not a regular file (a pipe, a device "
                    + "or a broken link); it is left alone");
        }
        Path parent = file.getParent();
        if (Files.exists(parent) && !Files.isDirectory(parent)) {
            throw new NotDirectoryException(parent.toString());
        }
        Files.createDirectories(parent);
        Path temporary = newFile(parent, "." + file.getFileName() + ".");
        try {
            content.writeTo(temporary);
            if (Files.isRegularFile(file) && Files.getFileStore(parent).supportsFileAttributeView("posix")) {
                Files.setPosixFilePermissions(temporary, Files.getPosixFilePermissions(file));
            }
            try {
                Files.move(temporary, file, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(temporary, file, StandardCopyOption.REPLACE_EXISTING);
            }
        } finally {
            Files.deleteIfExists(temporary);
        }
        return file;
    }

    /**
     * A new empty file in {@code folder}, named {@code prefix}, a number and {@code .part}, with the
     * permissions a new file gets. Not {@code Files.createTempFile}, whose files are private
     * (0600): moved into place they would make an image nobody else can read.
     */
    private static Path newFile(Path folder, String prefix) throws IOException {
        long number = System.nanoTime();
        for (int attempt = 0; ; attempt++) {
            Path candidate = folder.resolve(prefix + Long.toUnsignedString(number + attempt, 36) + ".part");
            try {
                return Files.createFile(candidate);
            } catch (FileAlreadyExistsException e) {
                if (attempt >= 100) {
                    throw e;
                }
            }
        }
    }
}
