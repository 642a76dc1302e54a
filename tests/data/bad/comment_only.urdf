<!-- A file that holds only this comment and no element. Must: FormatError::Xml (no root element). -->
