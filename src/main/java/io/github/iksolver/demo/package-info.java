/** The command-line demo: the manual's arm chasing a target. Not part of the library. */
package io.github.iksolver.demo;
