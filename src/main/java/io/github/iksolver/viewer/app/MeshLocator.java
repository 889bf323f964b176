package io.github.iksolver.viewer.app;

import io.github.iksolver.viewer.files.ModelFiles;

import java.net.URI;
import java.net.URISyntaxException;
import java.nio.file.Files;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * Finds the file a URDF mesh {@code filename} names, without ROS:
 *
 * <ul>
 *   <li>{@code package://NAME/rest}: the folder NAME found upward from the URDF file (one of
 *       its folders, or a folder NAME beside one of them), else in a package path folder (that
 *       folder itself if it is NAME, or its child NAME); {@code rest} must stay inside it. A
 *       Gazebo {@code model://NAME/rest} is found the same way;
 *   <li>{@code file:///absolute/path}, or an absolute path: that file;
 *   <li>anything else: a path relative to the URDF file's folder, which must stay inside the
 *       robot's package (the nearest folder upward holding a {@code package.xml}, else the
 *       folder above the URDF's own, where a description's {@code urdf} and {@code meshes}
 *       folders sit side by side): {@code ..} or a link climbing out is not followed.
 * </ul>
 */
public final class MeshLocator {
    private final Path urdfFolder;
    private final List<Path> packagePath;

    /** A file found, with the folder its own references (an OBJ's libraries) must stay inside. */
    record Located(Path file, Path folder) {
    }

    /** Why a file was not found, for a warning. */
    static final class NotFound extends Exception {
        private static final long serialVersionUID = 1L;

        NotFound(String message) {
            super(message);
        }
    }

    MeshLocator(Path urdf, List<Path> packagePath) {
        Path parent = urdf.toAbsolutePath().normalize().getParent();
        this.urdfFolder = parent == null ? Path.of("").toAbsolutePath() : parent;
        this.packagePath = List.copyOf(packagePath);
    }

    Located locate(String filename) throws NotFound {
        String scheme = filename.startsWith("package://") ? "package://" : filename.startsWith("model://") ? "model://"
                : null;
        if (scheme != null) {
            String rest = filename.substring(scheme.length());
            int slash = rest.indexOf('/');
            if (slash <= 0) {
                throw new NotFound(filename + ": a package URI needs package://NAME/path");
            }
            String name = rest.substring(0, slash);
            Path folder = packageFolder(name);
            if (folder == null) {
                throw new NotFound(filename + ": no folder '" + name + "' upward from " + urdfFolder
                        + (packagePath.isEmpty() ? "; name its parent with --package-path" : " or in the package path "
                        + packagePath));
            }
            Path file = ModelFiles.inside(folder, folder, rest.substring(slash + 1));
            if (file == null) {
                throw new NotFound(filename + ": leads outside package folder " + folder + ": not read");
            }
            return new Located(file, folder);
        }
        if (filename.startsWith("file:")) {
            Path file;
            try {
                file = Path.of(new URI(filename));
            } catch (URISyntaxException | IllegalArgumentException | java.nio.file.FileSystemNotFoundException e) {
                throw new NotFound(filename + ": not a file URI (file:///absolute/path)");
            }
            return new Located(file, file.getParent());
        }
        Path given;
        try {
            given = Path.of(filename);
        } catch (InvalidPathException e) {
            throw new NotFound(filename + ": not a path");
        }
        if (given.isAbsolute()) {
            return new Located(given, given.getParent());
        }
        Path root = packageRoot();
        Path file = ModelFiles.inside(root, urdfFolder, filename);
        if (file == null) {
            throw new NotFound(filename + ": leads outside the robot's folder " + root + ": not read");
        }
        return new Located(file, root);
    }

    /** The nearest folder upward from the URDF's that holds a package.xml; else the folder above the URDF's own. */
    private Path packageRoot() {
        for (Path folder = urdfFolder; folder != null; folder = folder.getParent()) {
            if (Files.isRegularFile(folder.resolve("package.xml"))) {
                return folder;
            }
        }
        return urdfFolder.getParent() == null ? urdfFolder : urdfFolder.getParent();
    }

    private Path packageFolder(String name) {
        if (name.equals("..") || name.equals(".") || name.contains("\\")) {
            return null;
        }
        List<Path> candidates = new ArrayList<>();
        for (Path folder = urdfFolder; folder != null; folder = folder.getParent()) {
            candidates.add(folder);
        }
        candidates.addAll(packagePath);
        for (Path folder : candidates) {
            Path own = folder.getFileName();
            if (own != null && own.toString().equals(name) && Files.isDirectory(folder)) {
                return folder;
            }
            Path child = folder.resolve(name);
            if (Files.isDirectory(child)) {
                return child;
            }
        }
        return null;
    }
}
