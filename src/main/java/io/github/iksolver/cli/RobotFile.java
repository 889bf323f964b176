package io.github.iksolver.cli;

import io.github.iksolver.ik.JointSystem;

import java.io.IOException;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;

/** A robot as the commands name it: a URDF file, a base link and one or more tip links. */
final class RobotFile {
    private RobotFile() {
    }

    /**
     * @return the joint system from {@code base} to the tips, in the order given
     * @throws UsageException naming the file, or the base and tips, and why they cannot be used
     */
    static JointSystem load(Path urdf, String base, List<String> tips) throws UsageException {
        try {
            return JointSystem.fromUrdf(urdf, base, tips.toArray(new String[0]));
        } catch (IOException e) {
            String reason = e instanceof NoSuchFileException ? "no such file" : e.getMessage();
            throw new UsageException("--urdf " + urdf + ": " + reason);
        } catch (IllegalArgumentException e) {
            StringBuilder named = new StringBuilder("--base " + base);
            for (String tip : tips) {
                named.append(" --tip ").append(tip);
            }
            throw new UsageException(named + ": " + e.getMessage());
        }
    }
}
