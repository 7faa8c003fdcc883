# Firmware: see firmware/README.md
