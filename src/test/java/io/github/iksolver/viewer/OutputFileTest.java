package io.github.iksolver.viewer;

import io.github.iksolver.viewer.files.OutputFile;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermission;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.Set;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

/** Images written over the command line get the permissions of any new file, PNG and GIF alike. */
class OutputFileTest {
    @TempDir
    Path folder;

    @Test
    void aPngAndAnotherImageGetTheModeANewFileGetsAndAReplacedFileKeepsItsOwn() throws Exception {
        assumeTrue(Files.getFileStore(folder).supportsFileAttributeView("posix"), "a POSIX file system");
        Set<PosixFilePermission> fresh = Files.getPosixFilePermissions(Files.createFile(folder.resolve("probe")));
        Path png = OutputFile.png(new BufferedImage(4, 3, BufferedImage.TYPE_INT_RGB), folder.resolve("a.png"));
        byte[] bytes = {'G', 'I', 'F', '8', '9', 'a'};
        Path gif = OutputFile.write(folder.resolve("a.gif"), written -> Files.write(written, bytes));
        assertEquals(fresh, Files.getPosixFilePermissions(png));
        assertEquals(fresh, Files.getPosixFilePermissions(gif));
        assertArrayEquals(bytes, Files.readAllBytes(gif));

        Set<PosixFilePermission> own = PosixFilePermissions.fromString("rw-r-----");
        Files.setPosixFilePermissions(gif, own);
        OutputFile.write(gif, written -> Files.write(written, bytes));
        assertEquals(own, Files.getPosixFilePermissions(gif), "a replaced file keeps its mode");
        try (var left = Files.list(folder)) {
            assertEquals(3, left.count(), "no part file left behind");
        }
    }
}
