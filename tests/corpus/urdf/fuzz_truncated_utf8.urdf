<?xml version="1.0"?>
<!-- Found by fuzz_urdf: a text ending in a UTF-8 lead byte (0xE9) made TinyXML, under urdfdom,
     read past the end of the text (an ASan heap-buffer-overflow). -->
<robot name="one_link">
  <link name="body">
    <inertial>
      <origin xyz="0 0 0" rpy
é