package io.github.iksolver.cli;

import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.ik.RobotBase;

import java.io.IOException;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * A robot as the commands name it: {@code --urdf FILE}, {@code --base LINK} and one or more
 * {@code --tip LINK}, each tip once, and {@code --floating} for a base that moves with the joints
 * (six values first: the base's position, then its rotation vector), read the same way by every
 * command.
 */
final class RobotFile {
    /** The options that name the robot, each taking one value. */
    static final List<String> OPTIONS = List.of("--urdf", "--base", "--tip");
    /** The option, without a value, for a floating base. */
    static final String FLOATING = "--floating";
    /** What it does, for each command's usage. */
    static final String FLOATING_MEANS = "the base floats: six values come first, its position (metres) and its "
            + "rotation vector (radians) in the world";

    private Path urdf;
    private String base;
    private boolean floating;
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

    /**
     * Takes {@link #FLOATING}.
     *
     * @throws UsageException if it was given already
     */
    void floating() throws UsageException {
        UsageException.once(floating, FLOATING);
        floating = true;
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

    /** {@link #load(Path, RobotBase, String, List)} of the robot named. */
    JointSystem load() throws UsageException {
        return load(urdf, floating ? RobotBase.FLOATING : RobotBase.FIXED, base, tips);
    }

    /**
     * @return the joint system from {@code base} to the tips, in the order given
     * @throws UsageException naming the file, or the base and tips, and why they cannot be used
     */
    static JointSystem load(Path urdf, RobotBase robotBase, String base, List<String> tips) throws UsageException {
        try {
            return JointSystem.fromUrdf(urdf, robotBase, base, tips.toArray(new String[0]));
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
