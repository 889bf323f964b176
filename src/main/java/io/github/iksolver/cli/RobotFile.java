package io.github.iksolver.cli;

import io.github.iksolver.ik.JointSystem;

import java.io.IOException;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * A robot as the commands name it: {@code --urdf FILE}, {@code --base LINK} and one or more
 * {@code --tip LINK}, each tip once, read the same way by every command.
 */
final class RobotFile {
    /** The options that name the robot, each taking one value. */
    static final List<String> OPTIONS = List.of("--urdf", "--base", "--tip");

    private Path urdf;
    private String base;
    private final List<String> tips = new ArrayList<>();

    /**
     * Takes one of {@link #OPTIONS} and its value.
     *
     * @throws UsageException for {@code --urdf} or {@code --base} given twice, or a tip named twice
     */
    void take(String option, String value) throws UsageException {
        switch (option) {
            case "--urdf" -> {
                UsageException.once(urdf != null, option);
                urdf = Path.of(value);
            }
            case "--base" -> {
                UsageException.once(base != null, option);
                base = value;
            }
            default -> {
                if (tips.contains(value)) {
                    throw new UsageException("--tip " + value + " is given twice; give each tip once");
                }
                tips.add(value);
            }
        }
    }

    /** @return whether the file, the base and at least one tip were named */
    boolean complete() {
        return urdf != null && base != null && !tips.isEmpty();
    }

    Path urdf() {
        return urdf;
    }

    String base() {
        return base;
    }

    /** @return the tips in the order named */
    List<String> tips() {
        return List.copyOf(tips);
    }

    /** {@link #load(Path, String, List)} of the robot named. */
    JointSystem load() throws UsageException {
        return load(urdf, base, tips);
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
