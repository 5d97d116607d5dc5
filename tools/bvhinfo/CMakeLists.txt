# bvhinfo: what a content author runs to see whether a BVH capture imports (text or --json).
kiosk_add_program(bvhinfo SOURCES main.cpp LIBS kiosk_cli kiosk_capture)
