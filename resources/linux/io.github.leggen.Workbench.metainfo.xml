<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.github.leggen.Workbench</id>
  <metadata_license>FSFAP</metadata_license>
  <name>LegGen Workbench</name>
  <summary>Evolve stable gaits of simulated legged robots</summary>
  <description>
    <p>
      LegGen Workbench evolves gaits for simulated four- and six-legged robots with a genetic
      algorithm (or CMA-ES) in the ODE physics engine.
    </p>
    <ul>
      <li>Design a robot in a form and see it in 3D as you type</li>
      <li>Watch evolution live: fitness per generation, every walk's instability against distance</li>
      <li>Replay and export the best gaits, as data or video</li>
      <li>Run whole experiment batches, headless or on a cluster, and follow them from the desktop</li>
    </ul>
  </description>
  <launchable type="desktop-id">io.github.leggen.Workbench.desktop</launchable>
  <provides>
    <binary>leggen</binary>
    <binary>leggen-cli</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>Education</category>
  </categories>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-21"/>
  </releases>
</component>
