<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metainfo for odomice-gui (installed to /usr/share/metainfo). -->
<component type="desktop-application">
  <id>io.github.odomice.odomice</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT AND GPL-3.0-or-later</project_license>
  <name>odomice</name>
  <summary>Track a robot's path with the optical mice under it</summary>
  <description>
    <p>
      odomice turns several cheap USB optical mice, mounted under a mobile robot,
      into a dead-reckoning odometer, after Mudrová et al. (EUROBOT 2010).
    </p>
    <ul>
      <li>Guided calibration of every mouse's mount angle, position and resolution</li>
      <li>The robot's path and each mouse's health, live or from a recording</li>
      <li>Leave-one-out rejection of a slipping or lifted mouse</li>
      <li>A built-in simulated robot, so every view works without mice</li>
    </ul>
  </description>
  <launchable type="desktop-id">io.github.odomice.odomice.desktop</launchable>
  <provides>
    <binary>odomice</binary>
    <binary>odomice-gui</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>Robotics</category>
  </categories>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="1.0.0" date="2026-12-12">
      <description>
        <p>First release: calibration, live and replayed tracking, Debian package.</p>
      </description>
    </release>
  </releases>
</component>
