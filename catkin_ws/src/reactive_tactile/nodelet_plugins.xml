<library path="lib/libreactive_tactile_nodelets">
  <class name="reactive_tactile/pressure_markers" type="reactive_tactile::PressureMarkersNodelet" base_class_type="nodelet::Nodelet">
    <description>Fingertip cells drawn at their places, coloured by pressure (MarkerArray).</description>
  </class>
</library>
