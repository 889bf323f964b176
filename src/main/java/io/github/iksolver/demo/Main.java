package io.github.iksolver.demo;
public final class Main { public static void main(String[] a) {} }
