# hal/systemd_notify against a datagram socket the test binds as $NOTIFY_SOCKET.
kiosk_add_test(systemd_notify_test SOURCES systemd_notifier_test.cpp LIBS kiosk_systemd_notify)
