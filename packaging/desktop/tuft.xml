<?xml version="1.0" encoding="UTF-8"?>
<!-- The tuft project file (docs/project-format.md): JSON, named *.tuft.json. The longer glob
     wins over *.json, so file managers open projects in tuft-modeler. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-tuft-project+json">
    <comment>tuft hairstyle project</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="io.github.tuft.modeler"/>
    <glob pattern="*.tuft.json" weight="60"/>
  </mime-type>
</mime-info>
